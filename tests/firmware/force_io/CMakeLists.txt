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

# The image alone in the engine's cage (tests/firmware/image_rig.hpp), linked only.
mitpar_add_gtest(force_io_image_test SOURCES force_io_image_test.cpp
                 LIBS mitpar_engine $<LINK_ONLY:mitpar_force_io_image>)
