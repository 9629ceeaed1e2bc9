add_subdirectory(jamming)
add_subdirectory(coalition)
add_subdirectory(random_failures)
add_subdirectory(node)
