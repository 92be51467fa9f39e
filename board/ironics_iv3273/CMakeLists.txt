mitpar_firmware_library(mitpar_iv3273_drivers system_controller.cpp)
    target_link_libraries(mitpar_iv3273_drivers PUBLIC mitpar_hal)
