# mitpar_series: everything around a series of assemblies that does not need the cell —
# the named experiments of thesis chapter 4, run-config files, the log of what the
# learner reports, its summary, the output files and plots, and the SeriesRunner seam
# (series_runner.hpp) the simulated cell implements.
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)

mitpar_host_library(mitpar_series
  experiments.cpp
  run_config.cpp
  make_plan.cpp
  series_log.cpp
  series_summary.cpp
  learning_axes.cpp
  csv_writers.cpp
  summary_json.cpp
  table_files.cpp
  gnuplot.cpp
  plots.cpp
  progress.cpp
  output_file.cpp
  series_outputs.cpp
  series_files.cpp
)
target_link_libraries(mitpar_series
  PUBLIC mitpar_plant
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
# Firmware libraries linked only: their no-exceptions rules are not this host code's.
foreach(firmware_lib mitpar_learner_image mitpar_learner mitpar_protocol mitpar_messaging mitpar_hal)
  target_link_libraries(mitpar_series PUBLIC $<LINK_ONLY:${firmware_lib}>)
endforeach()
