# One folder per device model of the ML501 board.
add_subdirectory(common)
add_subdirectory(bram)
add_subdirectory(i2c)
add_subdirectory(camera)
add_subdirectory(display)
add_subdirectory(memory)
add_subdirectory(harris_accel)
add_subdirectory(cmod)
