add_subdirectory(jamming)
add_subdirectory(coalition)
