# mitpar_cell: the whole cell in software (issue 5) — the cage, the scheduler, the three
# images, and the host's side: consoles, the assembly log reader, part changes.
mitpar_host_library(mitpar_cell
  assembly_log_reader.cpp
  part_changer.cpp
  cell.cpp
  series.cpp)
target_link_libraries(mitpar_cell PUBLIC mitpar_engine $<LINK_ONLY:mitpar_messaging>)
