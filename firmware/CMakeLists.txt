# The controller firmware. It includes only the register headers (*_regs.h) and the
# memory map; it links no model and no SystemC.
add_library(hvp_firmware src/harris_job.cpp)
target_include_directories(hvp_firmware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(hvp_firmware PRIVATE
  ${PROJECT_SOURCE_DIR}/models/camera ${PROJECT_SOURCE_DIR}/models/display ${PROJECT_SOURCE_DIR}/models/i2c
  ${PROJECT_SOURCE_DIR}/models/harris_accel ${PROJECT_SOURCE_DIR}/models/cmod)
target_link_libraries(hvp_firmware PRIVATE hvp_memory_map)
