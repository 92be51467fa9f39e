mitpar_add_gtest(force_io_test
  SOURCES
    jr3_stream_test.cpp
    decoupling_test.cpp
    offset_reset_test.cpp
    settle_detector_test.cpp
    task_forces_test.cpp
    overload_monitor_test.cpp
    force_io_service_test.cpp
    jr3_port_capture_test.cpp
    status_text_test.cpp
  LIBS mitpar_force_io)
