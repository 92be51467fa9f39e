# The emulated engine's foundations: the 68020 + 68881 cycle model (Capstone-decoded
# instructions timed with the manuals' tables), the per-block cost cache the engine charges
# from, and the memory regions' wait states.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAPSTONE REQUIRED IMPORTED_TARGET capstone)

mitpar_host_library(mitpar_emulated_timing
  mc68020_timing.cpp
  mc68881_timing.cpp
  operand_decoder.cpp
  fpu_instruction_cost.cpp
  cycle_model.cpp
  block_cost_cache.cpp)
target_link_libraries(mitpar_emulated_timing PUBLIC PkgConfig::CAPSTONE)

# The emulated engine: 68020s on Unicorn (emulated_cpu) sharing DPRAM and the memory board
# (cage_memory), three of them on one engine::CageModel in lockstep (emulated_cage), and
# what they cost on the target (timing_report).
find_package(nlohmann_json REQUIRED)
mitpar_host_library(mitpar_emulated cage_memory.cpp emulated_cpu.cpp emulated_cage.cpp
                    interrupt_timing.cpp timing_report.cpp)
target_link_libraries(mitpar_emulated PUBLIC mitpar_emulated_timing mitpar_m68020_exceptions
                      mitpar_engine mitpar_srec mitpar_rom_monitor
                      PRIVATE nlohmann_json::nlohmann_json)

# The boards' ROM monitor as the emulated cage models it (the dialogue mitpar-load speaks).
mitpar_host_library(mitpar_rom_monitor rom_monitor.cpp)
target_link_libraries(mitpar_rom_monitor PUBLIC mitpar_load_core mitpar_srec)

# The emulated cage with each board's console on a pseudo-terminal (mitpar-sim cage).
mitpar_host_library(mitpar_pty_cage pty_cage.cpp)
target_link_libraries(mitpar_pty_cage PUBLIC mitpar_emulated)

# The learner's branch-point decision timed on the emulated learner board, from the
# decision probe image (firmware/probes/).
mitpar_host_library(mitpar_decision_timing decision_timing.cpp call_timing.cpp)
target_link_libraries(mitpar_decision_timing PUBLIC mitpar_emulated mitpar_elf)
