mitpar_add_gtest(sim_cli_probe_test
  SOURCES probe_test.cpp
  LIBS mitpar_sim_cli)
mitpar_add_gtest(sim_cli_run_test
  SOURCES run_command_test.cpp
  LIBS mitpar_sim_cli)
