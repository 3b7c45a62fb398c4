# Shared helpers for the SystemC test suites.
add_library(hvp_sc_testing STATIC sc_testing.cpp)
target_include_directories(hvp_sc_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hvp_sc_testing PUBLIC SystemC::systemc GTest::gtest)
