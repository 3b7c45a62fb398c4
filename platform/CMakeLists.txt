# The board top, memory map and interconnect (filled by the memory-path and board issues).
add_library(hvp_bus bus.cpp)
target_include_directories(hvp_bus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hvp_bus PUBLIC SystemC::tlm)
