# cmake -DELF=... -DSREC=... -DREADELF=... -DHEADER=... -P image_checks.cmake
# An image's S-records are accepted by srecord's srec_info, their S0 header is HEADER
# (the image's name and version), and their start address (S7/S8/S9) is the ELF entry
# point.
foreach(var ELF SREC READELF HEADER)
  if(NOT ${var})
    message(FATAL_ERROR "image_checks: ${var} not given")
  endif()
endforeach()
find_program(SREC_INFO srec_info REQUIRED)

execute_process(COMMAND ${SREC_INFO} ${SREC} OUTPUT_VARIABLE info ERROR_VARIABLE info_error
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "srec_info rejected ${SREC}: ${info_error}")
endif()
if(NOT info MATCHES "Header: \"([^\n]*)\"\n")
  message(FATAL_ERROR "srec_info found no S0 header in ${SREC}:\n${info}")
endif()
if(NOT CMAKE_MATCH_1 STREQUAL HEADER)
  message(FATAL_ERROR "${SREC}: S0 header '${CMAKE_MATCH_1}', expected '${HEADER}'")
endif()
if(NOT info MATCHES "Execution Start Address: ([0-9A-Fa-f]+)")
  message(FATAL_ERROR "srec_info found no execution start address in ${SREC}:\n${info}")
endif()
math(EXPR srec_entry "0x${CMAKE_MATCH_1}" OUTPUT_FORMAT HEXADECIMAL)

execute_process(COMMAND ${READELF} -h ${ELF} OUTPUT_VARIABLE header RESULT_VARIABLE rc)
if(rc OR NOT header MATCHES "Entry point address: +0x([0-9a-fA-F]+)")
  message(FATAL_ERROR "readelf could not read the entry point of ${ELF}")
endif()
math(EXPR elf_entry "0x${CMAKE_MATCH_1}" OUTPUT_FORMAT HEXADECIMAL)

if(NOT srec_entry EQUAL elf_entry)
  message(FATAL_ERROR "${SREC}: start address ${srec_entry} is not the ELF entry ${elf_entry}")
endif()
message("${SREC}: accepted by srec_info, header '${HEADER}', start address ${srec_entry} = ELF entry")
