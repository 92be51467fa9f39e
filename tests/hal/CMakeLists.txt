mitpar_add_gtest(hal_test SOURCES shared_window_test.cpp LIBS mitpar_hal)
add_subdirectory(messaging)
