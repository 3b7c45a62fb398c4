hvp_add_gtest(accel_tests accel SYSTEMC SOURCES accel_test.cpp LIBS hvp_harris_accel)
target_include_directories(accel_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
hvp_add_gtest(row_layout_tests accel SOURCES row_layout_test.cpp LIBS hvp_row_layout)
hvp_add_gtest(accurate_mode_tests accel SYSTEMC SOURCES accurate_mode_test.cpp LIBS hvp_harris_accel hvp_memory)
