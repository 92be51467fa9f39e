# Any text as a sweep file (`mitpar-sim sweep --config FILE`), through to the grid.
mitpar_add_fuzz_target(sweep_spec_fuzz SOURCES sweep_spec_fuzz.cpp LIBS mitpar_sweep)
