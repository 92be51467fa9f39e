# Test suites mirror the source tree: tests/<layer>/... tests <layer>/...
foreach(layer toolchain learner hal board firmware host_sim)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
