add_subdirectory(series)
add_subdirectory(sweep)
