# mitpar_cell: the whole cell in software — the cage, its two engines (the native
# scheduler with the host-compiled images, the emulated 68020s with the cross-built ones),
# the host's side (consoles, the assembly log reader, part changes) and the
# SeriesRunner of `mitpar-sim run` and the cell probe of `mitpar-sim probe`.
mitpar_host_library(mitpar_cell
  assembly_log_reader.cpp
  part_changer.cpp
  cell_host.cpp
  cell.cpp
  firmware_images.cpp
  native_engine.cpp
  emulated_engine.cpp
  cell_operator.cpp
  cell_series_runner.cpp
  cell_probe.cpp)
target_link_libraries(mitpar_cell PUBLIC mitpar_engine mitpar_emulated mitpar_decision_timing
                      mitpar_series)
# Firmware libraries linked only: their no-exceptions rules are not this host code's.
foreach(firmware_lib mitpar_servo_image mitpar_force_io_image mitpar_learner_image mitpar_learner
        mitpar_protocol mitpar_messaging mitpar_hal)
  target_link_libraries(mitpar_cell PUBLIC $<LINK_ONLY:${firmware_lib}>)
endforeach()
