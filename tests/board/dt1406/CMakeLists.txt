mitpar_add_gtest(dt1406_drivers_test SOURCES analog_output_test.cpp
                 LIBS mitpar_dt1406_drivers mitpar_devices)
