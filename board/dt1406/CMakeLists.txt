mitpar_firmware_library(mitpar_dt1406_drivers dt1406.cpp)
target_link_libraries(mitpar_dt1406_drivers PUBLIC mitpar_hal)
# Written on the servo tick.
mitpar_board_speed_critical(dt1406.cpp)
