mitpar_add_gtest(cell_test
  SOURCES cell_test.cpp firmware_cell_test.cpp
  LIBS mitpar_cell)
