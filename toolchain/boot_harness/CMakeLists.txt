find_package(PkgConfig REQUIRED)
pkg_check_modules(UNICORN REQUIRED IMPORTED_TARGET unicorn)

mitpar_host_library(mitpar_boot_harness boot_harness.cpp)
target_link_libraries(mitpar_boot_harness PUBLIC PkgConfig::UNICORN)
