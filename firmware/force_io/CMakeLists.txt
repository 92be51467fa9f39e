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
target_link_libraries(mitpar_force_io PUBLIC mitpar_hal)
