cmake_minimum_required(VERSION 3.25)
project(mitpar VERSION 0.1.0 LANGUAGES C CXX ASM)

# Two builds from one tree: the host (tools, simulation, tests) and the boards
# (cross-compiled with toolchain/m68k-elf.cmake, which sets MITPAR_BOARD_BUILD).
option(MITPAR_BOARD_BUILD "Cross-build the 68020 images" OFF)
option(MITPAR_SANITIZE "Host build with AddressSanitizer and UBSan" OFF)
option(MITPAR_FUZZ "Host build of the libFuzzer targets only (clang; tests/fuzz/)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(MitparCompileOptions)
include(MitparVersion)

enable_testing()
if(NOT MITPAR_BOARD_BUILD)
  include(MitparTest)
  include(MitparBenchmark)
  include(MitparFuzz)
endif()

# Layers, bottom up (who may include whom: docs/architecture.md). Each adds only what its
# build can use.
foreach(layer toolchain learner hal board firmware host_sim)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

add_subdirectory(tests)
