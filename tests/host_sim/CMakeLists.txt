add_subdirectory(devices)
add_subdirectory(plant)
add_subdirectory(engine)
add_subdirectory(cli)
