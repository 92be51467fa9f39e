# mitpar-load: the host side of the ROM monitor download (S-records into the monitor's
# load command, then its go; the dialogue is a table in monitors/).
find_package(CLI11 CONFIG REQUIRED)
find_package(tomlplusplus REQUIRED)

mitpar_host_library(mitpar_load_core
  serial_port.cpp
  link.cpp
  monitor_dialogue.cpp
  download_session.cpp)
target_link_libraries(mitpar_load_core PUBLIC mitpar_srec tomlplusplus::tomlplusplus)

add_executable(mitpar-load main.cpp)
target_link_libraries(mitpar-load PRIVATE mitpar_load_core CLI11::CLI11 mitpar_warnings)
