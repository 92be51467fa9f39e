mitpar_add_gtest(sweep_test
  SOURCES seed_list_test.cpp sweep_spec_test.cpp sweep_grid_test.cpp shard_test.cpp
          series_folder_test.cpp process_pool_test.cpp sweep_run_test.cpp sweep_merge_test.cpp
          sweep_plots_test.cpp
  LIBS mitpar_sweep)
