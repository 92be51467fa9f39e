# The servo image's control services: six-axis PD with velocity estimation, set-point
# slewing, the safety supervisor, move-done detection and the `status` text. Knows hal/
# interfaces only.
mitpar_firmware_library(mitpar_servo
  axis_config.cpp
  dac_scale.cpp
  frozen_encoder_detector.cpp
  move_done_detector.cpp
  pd_law.cpp
  servo_controller.cpp
  servo_status.cpp
  status_format.cpp
  trip.cpp
  velocity_estimator.cpp)
target_link_libraries(mitpar_servo PUBLIC mitpar_decimal_text mitpar_hal)
# The tick: the control law and the move-done check.
mitpar_board_speed_critical(servo_controller.cpp move_done_detector.cpp servo_image.cpp)

# The servo image: the controller composed with the servo platform and the messaging.
mitpar_firmware_library(mitpar_servo_image servo_image.cpp)
target_link_libraries(mitpar_servo_image PUBLIC mitpar_servo mitpar_firmware_common mitpar_protocol mitpar_messaging mitpar_hal)
