# mitpar-sim, the host CLI (CLI11). One file per subcommand; the work each does lives in a
# library so the tests can run it without a process. cell_runner.cpp is where the
# simulated cell plugs its SeriesRunner in; `probe` runs the cell itself (mitpar_cell).
find_package(CLI11 CONFIG REQUIRED)

mitpar_host_library(mitpar_sim_cli
  plant_choice.cpp
  cage_command.cpp
  engine_choice.cpp
  figure_4_1.cpp
  figure_4_1_comparison.cpp
  probe_command.cpp
  series_execution.cpp
  run_command.cpp
  sweep_command.cpp
  merge_command.cpp
  table_command.cpp
)
target_link_libraries(mitpar_sim_cli PUBLIC mitpar_plant mitpar_series mitpar_sweep mitpar_cell
                      mitpar_pty_cage
                      CLI11::CLI11)

add_executable(mitpar-sim main.cpp cell_runner.cpp)
target_link_libraries(mitpar-sim PRIVATE mitpar_sim_cli mitpar_cell mitpar_warnings)
