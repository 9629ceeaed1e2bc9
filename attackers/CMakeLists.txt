add_subdirectory(jamming)
