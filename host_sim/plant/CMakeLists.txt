# mitpar_plant: what the three images sense and drive — peg and hole contact, the peg's
# compliance, six robot axes and the JR3. Units: see units.hpp.
find_package(tomlplusplus REQUIRED)

mitpar_host_library(mitpar_plant
  rng.cpp
  geometry.cpp
  friction.cpp
  peg_equilibrium.cpp
  axis.cpp
  robot_axes.cpp
  jr3_sensor.cpp
  jr3_reader.cpp
  initial_errors.cpp
  presets.cpp
  config_loader.cpp
  plant.cpp
)
# The JR3 stream and decoupling are the force/IO image's own (one definition of each).
# LINK_ONLY: link its objects without taking the firmware's -fno-exceptions/-fno-rtti.
target_link_libraries(mitpar_plant PUBLIC $<LINK_ONLY:mitpar_force_io>
                      PRIVATE tomlplusplus::tomlplusplus)
