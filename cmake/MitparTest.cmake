# mitpar_add_gtest(NAME SOURCES src... [LIBS lib...] [LABELS label...]): one GoogleTest
# suite. Suites mirror the source tree under tests/ and are registered with CTest. The
# `system` label marks whole-cell series: the `host` test preset leaves them out, the
# `system` one (the optimised build) runs only them.
find_package(GTest REQUIRED)
include(GoogleTest)

function(mitpar_add_gtest name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} GTest::gmock GTest::gtest_main mitpar_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  if(arg_LABELS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${arg_LABELS}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()
