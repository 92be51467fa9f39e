# board/<board>/: register-level drivers, board facts, start-up and linker scripts.
set(MITPAR_BOARD ironics_iv3201a CACHE STRING "The processor board the images are built for")
add_subdirectory(ironics_iv3201a)
