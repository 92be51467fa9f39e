add_subdirectory(srec)
add_subdirectory(elf)
add_subdirectory(mitpar_load)
add_subdirectory(boot_harness)
