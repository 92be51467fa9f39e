# board/cage/: how the cage is wired (cage_table.hpp, shared with the host's cage) and,
# for the boards, each image's platform built from the real drivers on MmioBus.
if(NOT MITPAR_BOARD_BUILD)
  return()
endif()

# One object per board: an image links only its own board's builder.
mitpar_firmware_library(mitpar_cage_platforms processor_board.cpp servo_board.cpp
                        force_io_board.cpp learner_board.cpp)
target_link_libraries(mitpar_cage_platforms PUBLIC mitpar_iv3201a_drivers mitpar_mvme340_drivers
                      mitpar_dt1401_drivers mitpar_dt1406_drivers mitpar_whedco_encoder_drivers
                      mitpar_iv3273_drivers mitpar_hal)
