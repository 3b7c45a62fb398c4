# One folder per device model of the ML501 board.
add_subdirectory(common)
add_subdirectory(bram)
add_subdirectory(memory)
