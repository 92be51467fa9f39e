# toolchain/: host-side image tools (the cross toolchain itself is toolchain/setup).
if(MITPAR_BOARD_BUILD)
  return()
endif()
add_subdirectory(boot_harness)
