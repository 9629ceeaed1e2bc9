add_subdirectory(csdp)
add_subdirectory(ipopt)
