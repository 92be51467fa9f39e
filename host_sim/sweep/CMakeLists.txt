# mitpar_sweep: grids of series (experiments x seeds x varied run-config keys) and what
# `merge` makes of them. It needs no cell: each series' work is handed in (sweep_run.hpp),
# so the tests run sweeps of scripted series.
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)

mitpar_host_library(mitpar_sweep
  flag_text.cpp
  text_file.cpp
  seed_list.cpp
  toml_values.cpp
  sweep_spec.cpp
  sweep_grid.cpp
  shard.cpp
  series_folder.cpp
  process_pool.cpp
  sweep_run.cpp
  sweep_contents.cpp
  sweep_csv.cpp
  sweep_table.cpp
  sweep_plots.cpp
)
target_link_libraries(mitpar_sweep
  PUBLIC mitpar_series tomlplusplus::tomlplusplus
  PRIVATE nlohmann_json::nlohmann_json)
