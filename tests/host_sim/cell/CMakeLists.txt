mitpar_add_gtest(cell_test
  SOURCES cell_test.cpp firmware_cell_test.cpp cell_safety_test.cpp cell_series_test.cpp
  LIBS mitpar_cell)
mitpar_add_benchmark(cell_step_bench
  SOURCES cell_bench.cpp
  LIBS mitpar_cell)
