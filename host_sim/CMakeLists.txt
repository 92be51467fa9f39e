# Host simulation: the plant (peg and hole, robot axes, JR3) and the mitpar-sim CLI.
# Host-only code; nothing here is built for the boards.
if(NOT MITPAR_BOARD_BUILD)
  add_subdirectory(plant)
  add_subdirectory(cli)
endif()
