mitpar_add_gtest(plant_contact_test
  SOURCES geometry_test.cpp equilibrium_test.cpp friction_test.cpp two_point_onset_test.cpp
  LIBS mitpar_plant)
mitpar_add_gtest(plant_parts_test
  SOURCES axis_test.cpp sensor_test.cpp config_test.cpp plant_test.cpp
  LIBS mitpar_plant)
mitpar_add_benchmark(plant_step_bench
  SOURCES plant_step_bench.cpp
  LIBS mitpar_plant)
