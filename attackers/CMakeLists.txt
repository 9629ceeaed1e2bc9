add_subdirectory(jamming)
add_subdirectory(coalition)
add_subdirectory(node)
