# Board drivers against register-level device models (host_sim/devices).
foreach(board common ironics_iv3201a ironics_iv3273 dt1401 dt1406 whedco_encoder mvme340 cage)
  add_subdirectory(${board})
endforeach()
