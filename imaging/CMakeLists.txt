# OpenCV-side helpers shared by the tools, the camera and display models and the
# tests: RGB555 conversion, the built-in synthetic scenes, corner CSV and marks,
# a fast (uncompressed) PNG writer. No SystemC.
find_package(ZLIB REQUIRED)
add_library(hvp_imaging src/rgb555.cpp src/scene.cpp src/corners_io.cpp src/png_writer.cpp)
target_include_directories(hvp_imaging PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hvp_imaging PUBLIC harris_core opencv_core opencv_imgproc opencv_imgcodecs
                                         PRIVATE ZLIB::ZLIB)
