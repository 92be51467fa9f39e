mitpar_add_gtest(plant_contact_test
  SOURCES geometry_test.cpp equilibrium_test.cpp
  LIBS mitpar_plant)
