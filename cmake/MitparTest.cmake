# mitpar_add_gtest(NAME SOURCES src... [LIBS lib...]): one GoogleTest suite.
# Suites mirror the source tree under tests/ and are registered with CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

function(mitpar_add_gtest name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} GTest::gmock GTest::gtest_main mitpar_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()
