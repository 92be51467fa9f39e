# A compile-fail test: a build whose hal/axis.hpp has a seventh axis (a copy of the real
# header with one more enumerator, name and count, first on the include path) must fail on
# the wiring table's check, and the same probe with the real header must build.
# Arguments: -DCXX=compiler -DSOURCE_DIR=project root -DWORK_DIR=scratch folder.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/override/hal")

file(READ "${SOURCE_DIR}/hal/axis.hpp" axes)
string(REPLACE "kPan, kTilt }" "kPan, kTilt, kGripper }" seven "${axes}")
string(REPLACE "kAxisCount = 6;" "kAxisCount = 7;" seven "${seven}")
string(REPLACE "\"Pan\", \"Tilt\"}" "\"Pan\", \"Tilt\", \"Gripper\"}" seven "${seven}")
if(seven STREQUAL axes OR NOT seven MATCHES "kGripper" OR NOT seven MATCHES "kAxisCount = 7"
   OR NOT seven MATCHES "\"Gripper\"")
  message(FATAL_ERROR "hal/axis.hpp no longer reads as this test expects: update the test")
endif()
file(WRITE "${WORK_DIR}/override/hal/axis.hpp" "${seven}")

set(probe "${SOURCE_DIR}/tests/board/cage/wiring_probe.cpp")
execute_process(COMMAND "${CXX}" -std=c++20 -fsyntax-only -I "${SOURCE_DIR}" "${probe}"
                RESULT_VARIABLE six_result ERROR_VARIABLE six_errors)
if(NOT six_result EQUAL 0)
  message(FATAL_ERROR "the probe does not build with the project's six axes:\n${six_errors}")
endif()

execute_process(COMMAND "${CXX}" -std=c++20 -fsyntax-only -I "${WORK_DIR}/override"
                        -I "${SOURCE_DIR}" "${probe}"
                RESULT_VARIABLE seven_result ERROR_VARIABLE seven_errors)
if(seven_result EQUAL 0)
  message(FATAL_ERROR "a seventh axis without its wiring row built")
endif()
if(NOT seven_errors MATCHES "every axis of hal/axis.hpp needs its row in kAxisWiring")
  message(FATAL_ERROR "a seventh axis failed, but not on the wiring check:\n${seven_errors}")
endif()
message(STATUS "a seventh, unwired axis is refused by the wiring table's check")
