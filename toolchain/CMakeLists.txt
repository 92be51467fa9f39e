# Image tools run on the host only; the board build sees none of them.
if(NOT MITPAR_BOARD_BUILD)
  add_subdirectory(srec)
  add_subdirectory(mitpar_load)
endif()
