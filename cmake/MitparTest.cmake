# mitpar_add_gtest(NAME SOURCES src... [LIBS lib...] [LABELS label...]): one GoogleTest
# suite. Suites mirror the source tree under tests/ and are registered with CTest. The
# `system` label marks whole-cell series: the `host` test preset leaves them out, the
# `system` one (the optimised build) runs only them.
find_package(GTest REQUIRED)
include(GoogleTest)

# Every suite runs with the project's LeakSanitizer suppressions (third-party libraries
# only; see the file).
set(MITPAR_LSAN_OPTIONS "suppressions=${PROJECT_SOURCE_DIR}/cmake/lsan_suppressions.txt")

function(mitpar_add_gtest name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} GTest::gmock GTest::gtest_main mitpar_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  set(properties ENVIRONMENT "LSAN_OPTIONS=${MITPAR_LSAN_OPTIONS}")
  if(arg_LABELS)
    list(APPEND properties LABELS "${arg_LABELS}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()
