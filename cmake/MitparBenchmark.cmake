# mitpar_add_benchmark(NAME SOURCES src... [LIBS lib...]): one Google Benchmark program,
# run by './mitpar bench' (never by the tests: timings are reported, not asserted).
find_package(benchmark REQUIRED)

function(mitpar_add_benchmark name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} benchmark::benchmark mitpar_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  set_property(GLOBAL APPEND PROPERTY MITPAR_BENCHMARKS ${name})
endfunction()
