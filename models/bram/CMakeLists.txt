# Dual-port block RAM (Virtex-5 RAMB36) and the access rules every memory target shares.
add_library(hvp_bram block_ram.cpp memory_access.cpp)
target_include_directories(hvp_bram PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hvp_bram PUBLIC SystemC::tlm)
