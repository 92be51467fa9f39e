find_package(PkgConfig REQUIRED)
pkg_check_modules(UNICORN REQUIRED IMPORTED_TARGET unicorn)

# The 68020 exception processing and stand-in monitor both Unicorn machines share: the
# boot harness and the emulated engine (host_sim/emulated).
mitpar_host_library(mitpar_m68020_exceptions exception_unit.cpp)
target_link_libraries(mitpar_m68020_exceptions PUBLIC PkgConfig::UNICORN)

mitpar_host_library(mitpar_boot_harness boot_harness.cpp)
target_link_libraries(mitpar_boot_harness PUBLIC mitpar_m68020_exceptions mitpar_srec)

find_package(CLI11 CONFIG REQUIRED)
add_executable(mitpar-boot main.cpp)
target_link_libraries(mitpar-boot PRIVATE mitpar_boot_harness CLI11::CLI11 mitpar_warnings)
