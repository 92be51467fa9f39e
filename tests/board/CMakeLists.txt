# Board drivers against register-level device models (host_sim/devices).
foreach(board ironics_iv3201a)
  add_subdirectory(${board})
endforeach()
