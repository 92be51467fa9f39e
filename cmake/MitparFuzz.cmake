# mitpar_add_fuzz_target(NAME SOURCES src... [LIBS lib...]): one libFuzzer target of the
# fuzz build (MITPAR_FUZZ, the `fuzz` preset), next to its seed corpus NAME_corpus/ in the
# same folder, and its libFuzzer dictionary NAME.dict if there is one; its work (corpus, findings, log) goes to <build>/fuzz/NAME/. Its CTest test (label `fuzz`) runs it for MITPAR_FUZZ_SECONDS (3 unless the
# environment says otherwise) through tests/fuzz/run_fuzz_target.sh, which fails when the
# target is missing, has no seeds, does not start or finds anything. The custom target
# `fuzz_targets` builds them all.
if(MITPAR_FUZZ)
  add_custom_target(fuzz_targets)
endif()

function(mitpar_add_fuzz_target name)
  if(NOT MITPAR_FUZZ)
    return()
  endif()
  cmake_parse_arguments(arg "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} mitpar_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz_targets ${name})
  add_test(NAME fuzz.${name}
           COMMAND ${PROJECT_SOURCE_DIR}/tests/fuzz/run_fuzz_target.sh ${name}
                   $<TARGET_FILE:${name}> ${CMAKE_CURRENT_SOURCE_DIR}/${name}_corpus
                   ${PROJECT_BINARY_DIR}/fuzz/${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz
                       ENVIRONMENT "LSAN_OPTIONS=${MITPAR_LSAN_OPTIONS}")
endfunction()
