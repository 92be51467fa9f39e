mitpar_add_gtest(engine_test
  SOURCES cage_model_test.cpp scheduler_test.cpp faults_test.cpp determinism_test.cpp
  LIBS mitpar_engine)
mitpar_add_benchmark(engine_step_bench
  SOURCES engine_step_bench.cpp
  LIBS mitpar_engine)
