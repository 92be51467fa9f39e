find_package(PkgConfig REQUIRED)
pkg_check_modules(UNICORN REQUIRED IMPORTED_TARGET unicorn)

mitpar_host_library(mitpar_boot_harness boot_harness.cpp)
target_link_libraries(mitpar_boot_harness PUBLIC PkgConfig::UNICORN)
target_link_libraries(mitpar_boot_harness PUBLIC mitpar_srec)

find_package(CLI11 CONFIG REQUIRED)
add_executable(mitpar-boot main.cpp)
target_link_libraries(mitpar-boot PRIVATE mitpar_boot_harness CLI11::CLI11 mitpar_warnings)
