add_subdirectory(csdp)
