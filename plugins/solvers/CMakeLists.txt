add_subdirectory(block_form)
add_subdirectory(csdp)
add_subdirectory(sdpa)
add_subdirectory(auto)
