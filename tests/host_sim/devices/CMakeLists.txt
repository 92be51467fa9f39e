mitpar_add_gtest(devices_test SOURCES model_bus_test.cpp LIBS mitpar_devices)
