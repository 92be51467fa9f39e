# CMake toolchain file for the IV-3201A boards: MC68020 + MC68881, bare metal, newlib.
# The compiler is the m68k-elf GCC that toolchain/setup builds and caches.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR m68k)

if(NOT MITPAR_M68K_PREFIX)
  if(DEFINED ENV{MITPAR_M68K_PREFIX})
    set(MITPAR_M68K_PREFIX $ENV{MITPAR_M68K_PREFIX})
  elseif(DEFINED ENV{MITPAR_CACHE})
    set(MITPAR_M68K_PREFIX $ENV{MITPAR_CACHE}/toolchain/current)
  else()
    set(MITPAR_M68K_PREFIX /var/cache/mitpar/toolchain/current)
  endif()
endif()
set(MITPAR_M68K_PREFIX ${MITPAR_M68K_PREFIX} CACHE PATH "m68k-elf toolchain prefix (toolchain/setup)")
if(NOT EXISTS ${MITPAR_M68K_PREFIX}/bin/m68k-elf-g++)
  message(FATAL_ERROR "no m68k-elf-g++ under ${MITPAR_M68K_PREFIX}: run toolchain/setup first")
endif()

set(CMAKE_C_COMPILER ${MITPAR_M68K_PREFIX}/bin/m68k-elf-gcc)
set(CMAKE_CXX_COMPILER ${MITPAR_M68K_PREFIX}/bin/m68k-elf-g++)
set(CMAKE_ASM_COMPILER ${MITPAR_M68K_PREFIX}/bin/m68k-elf-gcc)
set(CMAKE_OBJCOPY ${MITPAR_M68K_PREFIX}/bin/m68k-elf-objcopy CACHE FILEPATH "")
set(CMAKE_SIZE ${MITPAR_M68K_PREFIX}/bin/m68k-elf-size CACHE FILEPATH "")
set(CMAKE_NM ${MITPAR_M68K_PREFIX}/bin/m68k-elf-nm CACHE FILEPATH "")
set(CMAKE_READELF ${MITPAR_M68K_PREFIX}/bin/m68k-elf-readelf CACHE FILEPATH "")

set(MITPAR_CPU_FLAGS "-mcpu=68020 -m68881")
set(CMAKE_C_FLAGS_INIT "${MITPAR_CPU_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT "${MITPAR_CPU_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_ASM_FLAGS_INIT "${MITPAR_CPU_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${MITPAR_CPU_FLAGS} -nostartfiles -Wl,--gc-sections")

# Static libraries only: try_compile must not try to link a board image.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)

set(MITPAR_BOARD_BUILD ON CACHE BOOL "" FORCE)
