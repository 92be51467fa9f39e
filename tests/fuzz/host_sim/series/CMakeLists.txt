# Any text as a run config (`mitpar-sim run --config FILE`).
mitpar_add_fuzz_target(run_config_fuzz SOURCES run_config_fuzz.cpp LIBS mitpar_series)
