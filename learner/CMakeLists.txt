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
