mitpar_add_gtest(mvme340_drivers_test SOURCES timer_tick_test.cpp jr3_port_test.cpp clock_test.cpp
                 LIBS mitpar_mvme340_drivers mitpar_devices)
