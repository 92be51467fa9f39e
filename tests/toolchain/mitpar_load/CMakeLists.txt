# The loader against an in-process fake ROM monitor on a pseudo-terminal.
mitpar_add_gtest(mitpar_load_test
  SOURCES download_session_test.cpp monitor_dialogue_test.cpp serial_port_test.cpp
          fake_monitor.cpp
  LIBS mitpar_load_core)
target_compile_definitions(mitpar_load_test PRIVATE MITPAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
