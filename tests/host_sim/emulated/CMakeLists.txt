mitpar_add_gtest(emulated_timing_test
  SOURCES cycle_model_test.cpp fpu_cycle_model_test.cpp block_cost_cache_test.cpp
  LIBS mitpar_emulated_timing)
