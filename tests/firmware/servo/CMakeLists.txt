# The servo image's control services against fake HAL devices and a simulated axis.
mitpar_add_gtest(servo_controller_test
  SOURCES servo_controller_test.cpp servo_safety_test.cpp servo_parts_test.cpp
          move_done_detector_test.cpp
  LIBS mitpar_servo)

mitpar_add_benchmark(servo_tick_bench SOURCES servo_tick_bench.cpp LIBS mitpar_servo)

# The image as an application, alone in the engine's cage with the test standing in for
# the other boards (tests/firmware/image_rig.hpp). The image is linked only (its firmware
# compile rules are not the host test's), as the engine links the drivers.
mitpar_add_gtest(servo_image_test SOURCES servo_image_test.cpp
                 LIBS mitpar_engine $<LINK_ONLY:mitpar_servo_image>)
