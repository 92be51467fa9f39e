mitpar_add_gtest(cell_test
  SOURCES cell_test.cpp firmware_cell_test.cpp cell_safety_test.cpp cell_series_test.cpp
  LIBS mitpar_cell)
mitpar_add_benchmark(cell_step_bench
  SOURCES cell_bench.cpp
  LIBS mitpar_cell)
# The system test runs from the optimised build only (./mitpar test: ctest -L system).
mitpar_add_gtest(cell_system_test
  SOURCES cell_system_test.cpp
  LIBS mitpar_cell
  LABELS system)

# The cell on the emulated engine, with the images of the board build (./mitpar test
# builds them first): its boot, consoles and safety in the host run (label emulated), a
# short series optimised (label system).
find_package(nlohmann_json REQUIRED)
mitpar_add_gtest(emulated_engine_test
  SOURCES emulated_engine_test.cpp emulated_safety_test.cpp
  LIBS mitpar_cell nlohmann_json::nlohmann_json
  LABELS emulated)
mitpar_add_gtest(emulated_system_test
  SOURCES emulated_system_test.cpp
  LIBS mitpar_cell nlohmann_json::nlohmann_json
  LABELS system)
# Both engines over the same seeds (label agreement, optimised: ./mitpar agreement).
mitpar_add_gtest(engine_agreement_test
  SOURCES engine_agreement_test.cpp
  LIBS mitpar_cell
  LABELS agreement)
foreach(test cell_test emulated_engine_test emulated_system_test engine_agreement_test)
  target_compile_definitions(${test} PRIVATE MITPAR_M68K_BUILD_DIR="${MITPAR_M68K_BUILD_DIR}")
endforeach()
