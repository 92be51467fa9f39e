mitpar_add_gtest(emulated_timing_test
  SOURCES cycle_model_test.cpp fpu_cycle_model_test.cpp block_cost_cache_test.cpp
  LIBS mitpar_emulated_timing)
# The ROM monitor model against mitpar-load's real download session over a pty.
mitpar_add_gtest(rom_monitor_test SOURCES rom_monitor_test.cpp LIBS mitpar_rom_monitor)
