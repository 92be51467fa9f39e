# Drivers build for the host too (unit tests against device models); the start-up,
# runtime and image rules only for the board.
mitpar_firmware_library(mitpar_iv3201a_drivers duart_console.cpp location_monitor_mailbox.cpp)
target_link_libraries(mitpar_iv3201a_drivers PUBLIC mitpar_hal)

if(NOT MITPAR_BOARD_BUILD)
  return()
endif()

add_library(mitpar_iv3201a_startup OBJECT start.S isr_entry.S startup.cpp exceptions.cpp syscalls.cpp
            interrupts.cpp)
target_link_libraries(mitpar_iv3201a_startup PUBLIC mitpar_freestanding mitpar_hal)
target_include_directories(mitpar_iv3201a_startup PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(mitpar_iv3201a_startup PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

set(MITPAR_IV3201A_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "")

# mitpar_board_linker_script(OUT RAM_BASE base RAM_SIZE size): preprocess image.ld.in.
function(mitpar_board_linker_script out)
  cmake_parse_arguments(arg "" "RAM_BASE;RAM_SIZE" "" ${ARGN})
  set(defines)
  if(arg_RAM_BASE)
    list(APPEND defines -DRAM_BASE=${arg_RAM_BASE})
  endif()
  if(arg_RAM_SIZE)
    list(APPEND defines -DRAM_SIZE=${arg_RAM_SIZE})
  endif()
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_C_COMPILER} -E -P -undef -x c ${defines} -I${MITPAR_IV3201A_DIR}
            ${MITPAR_IV3201A_DIR}/image.ld.in -o ${out}
    DEPENDS ${MITPAR_IV3201A_DIR}/image.ld.in ${MITPAR_IV3201A_DIR}/board_table.hpp
    COMMENT "Linker script ${out}")
endfunction()

# mitpar_add_image(NAME SOURCES src... [LIBS lib...] [RAM_BASE b] [RAM_SIZE s]):
# <name>.elf, <name>.srec (its S0 header "<name> <version>") and <name>.map, with a size
# report that fails an image over its RAM budget.
function(mitpar_add_image name)
  cmake_parse_arguments(arg "" "RAM_BASE;RAM_SIZE" "SOURCES;LIBS" ${ARGN})
  set(script ${CMAKE_CURRENT_BINARY_DIR}/${name}.ld)
  mitpar_board_linker_script(${script} RAM_BASE ${arg_RAM_BASE} RAM_SIZE ${arg_RAM_SIZE})
  add_custom_target(${name}_linker_script DEPENDS ${script})

  set(header "${name} ${MITPAR_VERSION_STRING}")

  add_executable(${name} ${arg_SOURCES} $<TARGET_OBJECTS:mitpar_iv3201a_startup>)
  set_target_properties(${name} PROPERTIES OUTPUT_NAME ${name} SUFFIX .elf LINK_DEPENDS ${script})
  add_dependencies(${name} ${name}_linker_script)
  target_link_libraries(${name} PRIVATE ${arg_LIBS} mitpar_iv3201a_startup mitpar_iv3201a_drivers
                                        mitpar_hal mitpar_freestanding)
  # A RAM image on an MMU-less 68020 is writable and executable by nature: no RWX warning.
  target_link_options(${name} PRIVATE -T${script} -Wl,--orphan-handling=error -Wl,--no-warn-rwx-segments
                      -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map)
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DOBJCOPY=${CMAKE_OBJCOPY} -DELF=$<TARGET_FILE:${name}>
            -DSREC=$<TARGET_FILE_DIR:${name}>/${name}.srec "-DHEADER=${header}"
            -P ${PROJECT_SOURCE_DIR}/toolchain/image_srec.cmake
    COMMAND ${CMAKE_COMMAND} -DELF=$<TARGET_FILE:${name}> -DSIZE=${CMAKE_SIZE} -DNM=${CMAKE_NM}
            -P ${PROJECT_SOURCE_DIR}/toolchain/image_report.cmake
    VERBATIM)

  # Checks of the finished image (ctest in the board build).
  add_test(NAME image_${name}_fits_budget
           COMMAND ${CMAKE_COMMAND} -DELF=$<TARGET_FILE:${name}> -DSIZE=${CMAKE_SIZE}
                   -DNM=${CMAKE_NM} -P ${PROJECT_SOURCE_DIR}/toolchain/image_report.cmake)
  add_test(NAME image_${name}_srecord_and_entry
           COMMAND ${CMAKE_COMMAND} -DELF=$<TARGET_FILE:${name}>
                   -DSREC=$<TARGET_FILE_DIR:${name}>/${name}.srec -DREADELF=${CMAKE_READELF}
                   "-DHEADER=${header}"
                   -P ${PROJECT_SOURCE_DIR}/toolchain/image_checks.cmake)
endfunction()

# The linker script fails a link that brings an unexpected input section.
set(stray_script ${CMAKE_CURRENT_BINARY_DIR}/stray_check.ld)
mitpar_board_linker_script(${stray_script})
add_custom_target(stray_check_linker_script ALL DEPENDS ${stray_script})
add_test(NAME linker_script_rejects_stray_section
         COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} "-DFLAGS=${MITPAR_CPU_FLAGS}"
                 -DSCRIPT=${stray_script} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/stray_check
                 -P ${PROJECT_SOURCE_DIR}/toolchain/stray_section_check.cmake)
