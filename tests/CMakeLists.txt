add_subdirectory(common)
add_subdirectory(core)
add_subdirectory(platform)
add_subdirectory(memory)
