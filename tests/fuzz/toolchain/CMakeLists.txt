add_subdirectory(srec)
add_subdirectory(mitpar_load)
