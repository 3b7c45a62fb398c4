# The board top, memory map and interconnect (filled by the memory-path and board issues).
add_library(hvp_bus bus.cpp)
target_include_directories(hvp_bus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hvp_bus PUBLIC SystemC::tlm)

# The memory map and interrupt lines, shared by the board and the firmware (no SystemC).
add_library(hvp_memory_map INTERFACE)
target_include_directories(hvp_memory_map INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# The controller the firmware runs on, and the board top.
add_library(hvp_board controller.cpp ml501_board.cpp)
target_include_directories(hvp_board PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hvp_board PUBLIC hvp_bus hvp_memory_map hvp_firmware hvp_memory hvp_camera hvp_i2c hvp_display
                                      hvp_harris_accel hvp_cmod)
