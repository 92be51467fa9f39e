mitpar_add_gtest(cell_test
  SOURCES cell_test.cpp firmware_cell_test.cpp cell_safety_test.cpp cell_series_test.cpp
  LIBS mitpar_cell)
mitpar_add_benchmark(cell_step_bench
  SOURCES cell_bench.cpp
  LIBS mitpar_cell)
# The system test runs from the optimised build only (./mitpar test: ctest -L system).
mitpar_add_gtest(cell_system_test
  SOURCES cell_system_test.cpp
  LIBS mitpar_cell
  LABELS system)
