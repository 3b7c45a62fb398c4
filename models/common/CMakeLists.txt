# Building blocks shared by every device model.
add_library(hvp_model_common register_device.cpp)
target_include_directories(hvp_model_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hvp_model_common PUBLIC SystemC::tlm)
