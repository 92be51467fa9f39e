# mitpar_plant: what the three images sense and drive — peg and hole contact, the peg's
# compliance, six robot axes and the JR3 (issue 4). Units: see units.hpp.
find_package(tomlplusplus REQUIRED)

mitpar_host_library(mitpar_plant
  rng.cpp
  geometry.cpp
  friction.cpp
  peg_equilibrium.cpp
  axis.cpp
  robot_axes.cpp
  jr3_frame.cpp
  jr3_sensor.cpp
  initial_errors.cpp
  presets.cpp
  config_loader.cpp
  plant.cpp
)
target_link_libraries(mitpar_plant PRIVATE tomlplusplus::tomlplusplus)
