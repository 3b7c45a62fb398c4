hvp_add_gtest(firmware_tests firmware SYSTEMC SOURCES firmware_test.cpp LIBS hvp_board)
target_include_directories(firmware_tests PRIVATE ${PROJECT_SOURCE_DIR}/models/cmod)
