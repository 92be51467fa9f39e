mitpar_add_gtest(learner_test
  SOURCES
    state_space_test.cpp
    state_table_test.cpp
    random_test.cpp
    config_test.cpp
    decisions_test.cpp
    move_driver_test.cpp
    backtracking_test.cpp
    metrics_test.cpp
    table_text_format_test.cpp
    table_binary_format_test.cpp
    learning_series_test.cpp
  LIBS mitpar_learner)

mitpar_add_benchmark(learner_state_table_bench
  SOURCES state_table_bench.cpp
  LIBS mitpar_learner)
