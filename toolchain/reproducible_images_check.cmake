# cmake -DSOURCE=... -DBUILD=... -DWORK=... -DPREFIX=... -DVERSION=... -DIMAGES=a;b -P
#       reproducible_images_check.cmake
# The images do not depend on where the tree or its build folder is: the tree's files
# (as git lists them) are copied to WORK/src, the images cross-built there with the m68k
# preset (so in WORK/src/build/m68k) and their S-records compared with BUILD's, byte for
# byte. VERSION is the one BUILD was configured with (the copy has no git history).
foreach(var SOURCE BUILD WORK PREFIX VERSION IMAGES)
  if(NOT ${var})
    message(FATAL_ERROR "reproducible_images_check: ${var} not given")
  endif()
endforeach()
# A compiler launcher (a cache) could hand the copy the objects built from the tree.
unset(ENV{CMAKE_C_COMPILER_LAUNCHER})
unset(ENV{CMAKE_CXX_COMPILER_LAUNCHER})

execute_process(COMMAND git ls-files --cached --others --exclude-standard
                WORKING_DIRECTORY ${SOURCE} OUTPUT_VARIABLE listed RESULT_VARIABLE rc
                ERROR_VARIABLE error)
if(rc)
  message(FATAL_ERROR "reproducible_images_check: git could not list the files of ${SOURCE}: ${error}")
endif()
file(REMOVE_RECURSE ${WORK})
string(REPLACE "\n" ";" files "${listed}")
foreach(file IN LISTS files)
  if(file AND EXISTS "${SOURCE}/${file}" AND NOT IS_DIRECTORY "${SOURCE}/${file}")
    get_filename_component(folder "${WORK}/src/${file}" DIRECTORY)
    file(MAKE_DIRECTORY "${folder}")
    file(COPY_FILE "${SOURCE}/${file}" "${WORK}/src/${file}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} --preset m68k -DMITPAR_M68K_PREFIX=${PREFIX}
                        "-DMITPAR_VERSION_STRING=${VERSION}"
                WORKING_DIRECTORY ${WORK}/src OUTPUT_VARIABLE out ERROR_VARIABLE out
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "reproducible_images_check: the copy in ${WORK}/src did not configure:\n${out}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build --preset m68k --target ${IMAGES}
                WORKING_DIRECTORY ${WORK}/src OUTPUT_VARIABLE out ERROR_VARIABLE out
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "reproducible_images_check: the copy in ${WORK}/src did not build:\n${out}")
endif()

set(differ)
foreach(image IN LISTS IMAGES)
  set(ours ${BUILD}/firmware/${image}.srec)
  set(theirs ${WORK}/src/build/m68k/firmware/${image}.srec)
  file(SHA256 ${ours} ours_sum)
  file(SHA256 ${theirs} theirs_sum)
  if(ours_sum STREQUAL theirs_sum)
    message("${image}.srec: the same from ${SOURCE} and from ${WORK}/src (sha256 ${ours_sum})")
  else()
    list(APPEND differ "${ours} and ${theirs}")
  endif()
endforeach()
if(differ)
  string(REPLACE ";" "\n  " differ "${differ}")
  message(FATAL_ERROR "the same sources built at two paths gave different S-records:\n  ${differ}")
endif()
