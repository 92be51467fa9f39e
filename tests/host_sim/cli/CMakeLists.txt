mitpar_add_gtest(sim_cli_probe_test
  SOURCES probe_test.cpp figure_4_1_comparison_test.cpp
  LIBS mitpar_sim_cli)
mitpar_add_gtest(sim_cli_run_test
  SOURCES run_command_test.cpp
  LIBS mitpar_sim_cli)
# The mitpar-sim binary's `cage` subcommand, run as a process, with mitpar-load downloading
# the board build's images into it.
mitpar_add_gtest(sim_cli_cage_test
  SOURCES cage_command_test.cpp
  LABELS emulated)
add_dependencies(sim_cli_cage_test mitpar-sim mitpar-load)
target_compile_definitions(sim_cli_cage_test PRIVATE MITPAR_SIM_PATH="$<TARGET_FILE:mitpar-sim>"
                           MITPAR_LOAD_PATH="$<TARGET_FILE:mitpar-load>"
                           MITPAR_M68K_BUILD_DIR="${MITPAR_M68K_BUILD_DIR}")
mitpar_add_gtest(sim_cli_sweep_test
  SOURCES sweep_command_test.cpp
  LIBS mitpar_sim_cli)
