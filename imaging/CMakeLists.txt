# OpenCV-side helpers shared by the tools, the camera and display models and the
# tests: RGB555 conversion, the built-in synthetic scenes, corner CSV and marks,
# picture reading, a fast (uncompressed) PNG writer and the frame sources. No SystemC.
#
# Nothing here links OpenCV's imgcodecs, videoio or highgui: with their ~240
# dependencies they cost every process ~140 ms of dynamic linking. JPEG and PNG
# are decoded with libjpeg and libpng; the rest of OpenCV's I/O is the module
# hvp_opencv_io, dlopen()ed on first use (include/imaging/opencv_io.h).
add_library(hvp_opencv_io MODULE src/opencv_io_module.cpp)
target_include_directories(hvp_opencv_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hvp_opencv_io PRIVATE opencv_core opencv_imgcodecs opencv_videoio opencv_highgui)
# Next to the programs: the loader looks beside the running executable first.
set_target_properties(hvp_opencv_io PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Pixels without file I/O: RGB555 conversion and the synthetic scenes. What the
# device models may use (no codec is linked).
find_package(Libdeflate REQUIRED)  # the PNG writer's checksums and compression (cmake/FindLibdeflate.cmake)
add_library(hvp_pixels src/rgb555.cpp src/scene.cpp)
target_include_directories(hvp_pixels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hvp_pixels PUBLIC harris_core opencv_core opencv_imgproc)

# Files: pictures read and written, corner CSV and marks, OpenCV's own I/O on demand.
add_library(hvp_imaging src/corners_io.cpp src/png_writer.cpp src/picture_io.cpp src/opencv_io.cpp)
target_include_directories(hvp_imaging PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(hvp_imaging PRIVATE HVP_OPENCV_IO_MODULE="$<TARGET_FILE:hvp_opencv_io>")
target_link_libraries(hvp_imaging PUBLIC hvp_pixels harris_core opencv_core opencv_imgproc
                                  PRIVATE ZLIB::ZLIB Libdeflate::Libdeflate JPEG::JPEG PNG::PNG ${CMAKE_DL_LIBS})
add_dependencies(hvp_imaging hvp_opencv_io)

# Frame sources for the OV7720 model's interface (models/camera/frame_source.h):
# pictures in memory and the built-in scene (no codec), and the sources that read
# pictures, sequences, folders and videos (with hvp_imaging's codecs).
add_library(hvp_memory_sources src/memory_sources.cpp)
target_link_libraries(hvp_memory_sources PUBLIC hvp_frame_source hvp_pixels)
# Sequences, folders and videos read ahead, a frame on a thread of their own (read_ahead.h).
find_package(Threads REQUIRED)
add_library(hvp_frame_sources src/frame_sources.cpp src/read_ahead.cpp)
target_link_libraries(hvp_frame_sources PUBLIC hvp_memory_sources hvp_imaging Threads::Threads)

# The displayed frames as compressed PNGs, written on a thread of their own
# (include/imaging/frame_writer.h): the sink of the CH7301C's on_frame callback,
# outside the models (which do no file I/O).
add_library(hvp_frame_output src/png_deflate.cpp src/frame_writer.cpp)
target_link_libraries(hvp_frame_output PUBLIC hvp_imaging Threads::Threads PRIVATE Libdeflate::Libdeflate)
