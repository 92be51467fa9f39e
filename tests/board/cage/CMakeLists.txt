# The cage's composition: the wiring table refuses a seventh axis without its row.
add_test(NAME cage_wiring_refuses_an_unwired_axis
         COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/seventh_axis
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/axis_wiring_check.cmake)

mitpar_add_gtest(cage_table_test SOURCES cage_table_test.cpp LIBS mitpar_cage_composition)
