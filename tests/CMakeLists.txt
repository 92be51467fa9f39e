# Test suites mirror the source tree: tests/<layer>/... tests <layer>/...
if(MITPAR_BOARD_BUILD)
  # Board-side pieces of the tests: images built only to be run by host tests.
  add_subdirectory(firmware/boot_check)
  add_subdirectory(firmware/isr_check)
  return()
endif()

# The fuzz build has the fuzz targets only (tests/fuzz/, the same tree again).
if(MITPAR_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

# The board build whose images the emulated-engine tests run (./mitpar test builds it first).
if(NOT MITPAR_M68K_BUILD_DIR)
  set(MITPAR_M68K_BUILD_DIR ${PROJECT_SOURCE_DIR}/build/m68k)
endif()

foreach(layer toolchain learner hal board firmware host_sim cluster)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
