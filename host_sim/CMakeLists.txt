# host_sim/: host-only simulation: register-level device models, the plant (peg and
# hole, robot axes, JR3), sweeps of series (sweep/), the mitpar-sim CLI and the emulated
# engine's timing (emulated/).
# Nothing here is built for the boards.
if(NOT MITPAR_BOARD_BUILD)
  add_subdirectory(devices)
  add_subdirectory(plant)
  add_subdirectory(engine)
  add_subdirectory(series)
  add_subdirectory(sweep)
  add_subdirectory(cell)
  add_subdirectory(cli)
  add_subdirectory(emulated)
endif()
