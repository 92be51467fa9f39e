# board/<board>/: register-level drivers, board facts, start-up and linker scripts.
add_subdirectory(ironics_iv3201a)

# The VME boards of the cage: one folder and one board table each.
foreach(vme_board ironics_iv3273 dt1401 dt1406 whedco_encoder mvme340)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${vme_board}/CMakeLists.txt)
    add_subdirectory(${vme_board})
  endif()
endforeach()

# The cage as wired, and the boards' platform builders (after the boards they use).
add_subdirectory(cage)
