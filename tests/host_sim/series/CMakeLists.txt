mitpar_add_gtest(series_test
  SOURCES experiments_test.cpp run_config_test.cpp series_summary_test.cpp learning_axes_test.cpp
          writers_test.cpp table_files_test.cpp plots_test.cpp series_log_test.cpp
          series_files_test.cpp
  LIBS mitpar_series)
