# host_sim/: host-only simulation (device models, plant, engines).
if(NOT MITPAR_BOARD_BUILD)
  add_subdirectory(devices)
endif()
