# board/cage/: the cage as it is put together (cage_table.hpp) and one driver set per
# image (servo_drivers.hpp, force_io_drivers.hpp), templated on the bus: headers both the
# board build and the host's cage compose from. For the boards, each image's platform
# built from those driver sets on MmioBus.
add_library(mitpar_cage_composition INTERFACE)
target_link_libraries(mitpar_cage_composition INTERFACE mitpar_hal)

if(NOT MITPAR_BOARD_BUILD)
  return()
endif()

# One object per board: an image links only its own board's builder.
mitpar_firmware_library(mitpar_cage_platforms processor_board.cpp servo_board.cpp
                        force_io_board.cpp learner_board.cpp)
# The servo's drivers, instantiated here, run on its tick.
mitpar_board_speed_critical(servo_board.cpp)
target_link_libraries(mitpar_cage_platforms PUBLIC mitpar_cage_composition mitpar_iv3201a_drivers
                      mitpar_mvme340_drivers mitpar_dt1401_drivers mitpar_dt1406_drivers
                      mitpar_whedco_encoder_drivers mitpar_iv3273_drivers mitpar_hal)
