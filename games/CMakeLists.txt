add_subdirectory(mas_connectivity)
add_subdirectory(markets)
add_subdirectory(finite)
