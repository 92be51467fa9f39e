# The boot smoke test runs the images of the board build (./mitpar test builds it first).
if(NOT MITPAR_M68K_BUILD_DIR)
  set(MITPAR_M68K_BUILD_DIR ${PROJECT_SOURCE_DIR}/build/m68k)
endif()
# The product images run on their boards of the host simulation's cage (cage_devices.cpp):
# the engine's device models answer their registers.
mitpar_add_gtest(boot_smoke_test SOURCES boot_smoke_test.cpp cage_devices.cpp
                 LIBS mitpar_boot_harness mitpar_srec mitpar_engine $<LINK_ONLY:mitpar_protocol>)
target_compile_definitions(boot_smoke_test PRIVATE MITPAR_M68K_BUILD_DIR="${MITPAR_M68K_BUILD_DIR}")
# The cross-built images' symbol tables: no heap-hungry number conversions linked.
mitpar_add_gtest(image_symbols_test SOURCES image_symbols_test.cpp LIBS mitpar_elf)
target_compile_definitions(image_symbols_test PRIVATE MITPAR_M68K_BUILD_DIR="${MITPAR_M68K_BUILD_DIR}")
add_subdirectory(common)
add_subdirectory(protocol)
add_subdirectory(force_io)
add_subdirectory(servo)
add_subdirectory(learner)
