# The servo image's control services against fake HAL devices and a simulated axis.
mitpar_add_gtest(servo_controller_test
  SOURCES servo_controller_test.cpp servo_safety_test.cpp servo_parts_test.cpp
  LIBS mitpar_servo)

mitpar_add_benchmark(servo_tick_bench SOURCES servo_tick_bench.cpp LIBS mitpar_servo)
