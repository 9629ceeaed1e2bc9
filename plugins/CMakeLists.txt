add_subdirectory(solvers)
add_subdirectory(concepts)
