# cmake -DCXX=... -DFLAGS=... -DSCRIPT=... -DWORK=... -P stray_section_check.cmake
# The board linker script must fail a link that brings an unexpected input section,
# and still link the same program without it (so the failure is the section's).
foreach(var CXX SCRIPT WORK)
  if(NOT ${var})
    message(FATAL_ERROR "stray_section_check: ${var} not given")
  endif()
endforeach()
separate_arguments(flags UNIX_COMMAND "${FLAGS}")
file(MAKE_DIRECTORY ${WORK})

function(try_link name source result_var output_var)
  file(WRITE ${WORK}/${name}.cpp "${source}")
  execute_process(
    COMMAND ${CXX} ${flags} -nostartfiles -nostdlib -T${SCRIPT} -Wl,--orphan-handling=error -Wl,--no-warn-rwx-segments
            -Wl,-e,_start ${WORK}/${name}.cpp -o ${WORK}/${name}.elf
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${result_var} ${rc} PARENT_SCOPE)
  set(${output_var} "${out}${err}" PARENT_SCOPE)
endfunction()

set(program "extern \"C\" void _start() { for (;;) {} }\nint table[4] = {1, 2, 3, 4};\n")
try_link(clean "${program}" rc out)
if(rc)
  message(FATAL_ERROR "the control program without a stray section did not link:\n${out}")
endif()

try_link(stray "${program}[[gnu::section(\".stray\"), gnu::used]] int stray = 5;\n" rc out)
if(NOT rc)
  message(FATAL_ERROR "a link with a stray '.stray' section succeeded; the linker script must reject it")
endif()
if(NOT out MATCHES "\\.stray")
  message(FATAL_ERROR "the link failed, but not because of the '.stray' section:\n${out}")
endif()
message("a stray section fails the link, as it must:\n${out}")
