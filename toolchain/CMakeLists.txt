# toolchain/: host-side image tools (the cross toolchain itself is toolchain/setup).
# The board build sees none of them.
if(NOT MITPAR_BOARD_BUILD)
  add_subdirectory(srec)
  add_subdirectory(elf)
  add_subdirectory(mitpar_load)
  add_subdirectory(boot_harness)
endif()
