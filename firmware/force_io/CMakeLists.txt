# The force/IO image's services: JR3 stream, decoupling, offsets, settling, force
# derivatives, overload and liveness, the status text. The image (main.cpp) is added by
# firmware/CMakeLists.txt with the others.
mitpar_firmware_library(mitpar_force_io
  wrench.cpp
  jr3_stream.cpp
  decoupling.cpp
  offset_reset.cpp
  settle_detector.cpp
  task_forces.cpp
  overload_monitor.cpp
  force_io_service.cpp
  jr3_port_capture.cpp
  status_text.cpp)
target_link_libraries(mitpar_force_io PUBLIC mitpar_decimal_text mitpar_hal)

# The force/IO image: the service composed with the force/IO platform and the messaging.
mitpar_firmware_library(mitpar_force_io_image force_io_image.cpp)
target_link_libraries(mitpar_force_io_image PUBLIC mitpar_force_io mitpar_firmware_common mitpar_protocol mitpar_messaging mitpar_hal)
