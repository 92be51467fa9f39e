mitpar_add_gtest(dt1401_drivers_test
  SOURCES analog_input_test.cpp analog_output_test.cpp digital_io_test.cpp
  LIBS mitpar_dt1401_drivers mitpar_devices)
