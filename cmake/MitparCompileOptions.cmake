# Compile options shared by all project code.
#   mitpar_warnings      warnings as errors, for every project target
#   mitpar_freestanding  the firmware rules: no exceptions, no RTTI (host and board alike)

add_library(mitpar_warnings INTERFACE)
target_compile_options(mitpar_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:C,CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wcast-align -Wformat=2 -Werror>
  $<$<COMPILE_LANGUAGE:CXX>:-Wnon-virtual-dtor -Woverloaded-virtual>)

add_library(mitpar_freestanding INTERFACE)
target_compile_options(mitpar_freestanding INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics>)
target_link_libraries(mitpar_freestanding INTERFACE mitpar_warnings)

# The board images name no folder of this machine: an __FILE__ (assert) or debug
# information gives its path from the tree's root
# (toolchain/reproducible_images_check.cmake checks the images).
if(MITPAR_BOARD_BUILD)
  add_compile_options(-ffile-prefix-map=${PROJECT_SOURCE_DIR}/=)
endif()

if(MITPAR_SANITIZE AND NOT MITPAR_BOARD_BUILD)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The fuzz build (clang, cmake/MitparFuzz.cmake): every object carries libFuzzer's
# coverage and both sanitizers; only the fuzz targets link libFuzzer's main. -O1 keeps
# the executions per second up without losing the sanitizers' reports.
if(MITPAR_FUZZ AND NOT MITPAR_BOARD_BUILD)
  add_compile_options(-O1 -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# mitpar_firmware_library(NAME SOURCES...): a library of firmware code (learner/, hal/,
# board/, firmware/). Built freestanding for both the board and the host, with a test
# that its objects reference no heap, exception or RTTI symbols.
function(mitpar_firmware_library name)
  add_library(${name} STATIC ${ARGN})
  target_link_libraries(${name} PUBLIC mitpar_freestanding)
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  if(CMAKE_NM)
    add_test(NAME ${name}_no_heap_symbols
             COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DARCHIVE=$<TARGET_FILE:${name}>
                     -P ${PROJECT_SOURCE_DIR}/cmake/check_firmware_symbols.cmake)
  endif()
endfunction()

# mitpar_host_library(NAME SOURCES...): a library of host-only code (tools, simulation).
function(mitpar_host_library name)
  add_library(${name} STATIC ${ARGN})
  target_link_libraries(${name} PUBLIC mitpar_warnings)
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
endfunction()

# mitpar_board_speed_critical(SOURCES...): on the boards these sources are optimised for
# speed (-O3: the axis loops unrolled) rather than size (the build type's -Os): code on an
# interrupt's path that is timed against its budget
# (tests/host_sim/emulated/servo_tick_budget_test.cpp). Called in the directory that lists
# the sources.
function(mitpar_board_speed_critical)
  if(MITPAR_BOARD_BUILD)
    set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS -O3)
  endif()
endfunction()
