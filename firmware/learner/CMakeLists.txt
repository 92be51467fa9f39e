# The learner image's services: the series machine around the logic-branching library and
# the §4.1 probe beside it, the A/B table store on the memory board, the operator console,
# and LearnerImage, which composes them with the learner platform and the cell's channels.
# The board image (main.cpp) is added by firmware/CMakeLists.txt with the others.
mitpar_firmware_library(mitpar_learner_image
  names.cpp
  series_window.cpp
  table_store.cpp
  probe_driver.cpp
  learner_service.cpp
  config_keys.cpp
  table_loader.cpp
  learner_console.cpp
  learner_image.cpp)
target_link_libraries(mitpar_learner_image PUBLIC mitpar_learner mitpar_protocol mitpar_messaging mitpar_firmware_common mitpar_hal)
