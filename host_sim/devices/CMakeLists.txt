# Register-level device models for host tests and a later full emulator. They know
# the board tables (register maps), never the drivers.
mitpar_host_library(mitpar_devices
  model_bus.cpp
  irq_line.cpp
  recording_bus.cpp
  mc68681_model.cpp
  iv3201a_mailbox_model.cpp
  iv3273_model.cpp
  word_register_model.cpp
  dt1401_model.cpp
  dt1406_model.cpp
  whedco_encoder_model.cpp
  mc68230_model.cpp)
