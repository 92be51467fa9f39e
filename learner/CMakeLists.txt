# The logic-branching assembly algorithm (thesis ch. 2 and 4, Appendix D): freestanding,
# the same sources on the learner board and in the host simulation.
mitpar_firmware_library(mitpar_learner
  state_space.cpp
  state_table.cpp
  config.cpp
  random.cpp
  decisions.cpp
  move_driver.cpp
  backtracking.cpp
  metrics.cpp
  table_text_format.cpp
  table_binary_format.cpp
  crc32.cpp)

# The learner must not allocate or throw: its objects may not reference the heap, the
# exception machinery or RTTI. Checked on the board build and, where nm is at hand, on
# the host build (sanitizer runtime symbols are not in the learner's own objects).
if(MITPAR_BOARD_BUILD)
  enable_testing()  # the top level enables testing only on the host
endif()
if(CMAKE_NM)
  add_test(NAME learner_no_heap_symbols
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DARCHIVE=$<TARGET_FILE:mitpar_learner>
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_heap.cmake)
endif()
