mitpar_add_gtest(emulated_timing_test
  SOURCES cycle_model_test.cpp fpu_cycle_model_test.cpp block_cost_cache_test.cpp
  LIBS mitpar_emulated_timing)
mitpar_add_gtest(emulated_cpu_test
  SOURCES emulated_cpu_test.cpp interrupt_timing_test.cpp
  LIBS mitpar_emulated $<LINK_ONLY:mitpar_messaging>)
# The three product images of the board build together on the emulated cage (./mitpar test
# builds them first). Part of the host run (label emulated): a few hundred simulated ms.
mitpar_add_gtest(emulated_cage_test
  SOURCES emulated_cage_test.cpp
  LIBS mitpar_emulated $<LINK_ONLY:mitpar_messaging>
  LABELS emulated)
target_compile_definitions(emulated_cage_test PRIVATE MITPAR_M68K_BUILD_DIR="${MITPAR_M68K_BUILD_DIR}")
# The servo tick's budget on the board (label emulated: about three simulated seconds).
mitpar_add_gtest(servo_tick_budget_test
  SOURCES servo_tick_budget_test.cpp
  LIBS mitpar_emulated mitpar_servo $<LINK_ONLY:mitpar_messaging>
  LABELS emulated)
target_compile_definitions(servo_tick_budget_test PRIVATE MITPAR_M68K_BUILD_DIR="${MITPAR_M68K_BUILD_DIR}")
mitpar_add_benchmark(emulated_cage_bench
  SOURCES emulated_cage_bench.cpp
  LIBS mitpar_emulated $<LINK_ONLY:mitpar_messaging>)
target_compile_definitions(emulated_cage_bench PRIVATE MITPAR_M68K_BUILD_DIR="${MITPAR_M68K_BUILD_DIR}")

# The ROM monitor model against mitpar-load's real download session over a pty.
mitpar_add_gtest(rom_monitor_test SOURCES rom_monitor_test.cpp LIBS mitpar_rom_monitor)

# The virtual cage on pseudo-terminals: mitpar-load's real download session sends each
# image over its board's pty (label emulated: about a simulated second and a half).
mitpar_add_gtest(pty_cage_test
  SOURCES pty_cage_test.cpp
  LIBS mitpar_pty_cage mitpar_load_core $<LINK_ONLY:mitpar_messaging>
  LABELS emulated)
target_compile_definitions(pty_cage_test PRIVATE MITPAR_M68K_BUILD_DIR="${MITPAR_M68K_BUILD_DIR}")

# The learner's branch-point decision timed from the decision probe image of the board
# build (label emulated: a few simulated seconds on one CPU).
mitpar_add_gtest(decision_timing_test
  SOURCES decision_timing_test.cpp
  LIBS mitpar_decision_timing $<LINK_ONLY:mitpar_messaging>
  LABELS emulated)
target_compile_definitions(decision_timing_test PRIVATE MITPAR_M68K_BUILD_DIR="${MITPAR_M68K_BUILD_DIR}")
