# firmware/<image>/: composition roots. They know hal/ interfaces, never a board:
# mitpar_add_image comes from the processor board (board/ironics_iv3201a), and the
# platform each image runs on from the board's builders (hal/board_platforms.hpp,
# board/cage).
add_subdirectory(protocol)

# Real values as decimal text without the heap, for every image's console and status.
mitpar_firmware_library(mitpar_decimal_text common/decimal_text.cpp)

mitpar_firmware_library(mitpar_firmware_common common/banner.cpp common/line_reader.cpp common/command_console.cpp common/links.cpp)
target_link_libraries(mitpar_firmware_common PUBLIC mitpar_decimal_text mitpar_protocol mitpar_messaging mitpar_hal)
target_compile_definitions(mitpar_firmware_common PRIVATE MITPAR_VERSION="${MITPAR_VERSION_STRING}")

add_subdirectory(force_io)
add_subdirectory(servo)
add_subdirectory(learner)

if(MITPAR_BOARD_BUILD)
  set(images servo force_io learner)
  foreach(image ${images})
    mitpar_add_image(${image} SOURCES ${image}/main.cpp
                     LIBS mitpar_${image}_image mitpar_cage_platforms mitpar_firmware_common)
  endforeach()
  add_subdirectory(probes)
  # The same sources at another path, built in a build folder at another path, give the
  # same S-records (the check builds the images a second time).
  add_test(NAME images_reproducible
           COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
                   -DWORK=${PROJECT_BINARY_DIR}/reproducible_check
                   -DPREFIX=${MITPAR_M68K_PREFIX} "-DVERSION=${MITPAR_VERSION_STRING}"
                   "-DIMAGES=${images}"
                   -P ${PROJECT_SOURCE_DIR}/toolchain/reproducible_images_check.cmake)
  set_tests_properties(images_reproducible PROPERTIES TIMEOUT 1800)
endif()
