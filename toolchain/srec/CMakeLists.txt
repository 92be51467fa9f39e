# S-record reader/writer shared by mitpar-load and the 68020 emulator.
mitpar_host_library(mitpar_srec
  record.cpp
  image.cpp
  reader.cpp
  writer.cpp)
find_package(fmt REQUIRED)
target_link_libraries(mitpar_srec PUBLIC fmt::fmt)
