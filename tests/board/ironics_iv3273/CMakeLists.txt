mitpar_add_gtest(iv3273_drivers_test SOURCES system_controller_test.cpp
                 LIBS mitpar_iv3273_drivers mitpar_devices)
