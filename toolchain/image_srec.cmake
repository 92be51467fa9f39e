# cmake -DOBJCOPY=... -DELF=... -DSREC=... -DHEADER=... -P image_srec.cmake
# Writes an image's S-records. objcopy puts the output file's name, as it is given, in the
# S0 record; so the file is written under the name HEADER (the image's name and version)
# in SREC's folder, then renamed to SREC. The build folder's path stays out of the file,
# and the same sources built in another folder give the same file, byte for byte.
foreach(var OBJCOPY ELF SREC HEADER)
  if(NOT ${var})
    message(FATAL_ERROR "image_srec: ${var} not given")
  endif()
endforeach()
if(HEADER MATCHES "/")
  message(FATAL_ERROR "image_srec: the header '${HEADER}' must not contain '/'")
endif()

get_filename_component(folder "${SREC}" DIRECTORY)
execute_process(COMMAND ${OBJCOPY} -O srec --srec-len=32 ${ELF} ${HEADER}
                WORKING_DIRECTORY ${folder} RESULT_VARIABLE rc ERROR_VARIABLE error)
if(rc)
  message(FATAL_ERROR "image_srec: objcopy could not write the S-records of ${ELF}: ${error}")
endif()
file(RENAME "${folder}/${HEADER}" "${SREC}")
