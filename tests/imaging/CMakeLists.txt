find_package(Libdeflate REQUIRED)  # the PNG tests build their expected files with it (cmake/FindLibdeflate.cmake)
hvp_add_gtest(imaging_tests imaging
  SOURCES png_writer_test.cpp picture_io_test.cpp
  LIBS hvp_imaging hvp_test_files opencv_imgcodecs ZLIB::ZLIB)
hvp_add_gtest(frame_output_tests imaging
  SOURCES png_deflate_test.cpp
  LIBS hvp_frame_output opencv_imgcodecs hvp_test_files Libdeflate::Libdeflate ZLIB::ZLIB)
# The frame sources the sensors take pictures from (files, memory, the built-in scene).
hvp_add_gtest(frame_source_tests imaging SOURCES frame_source_test.cpp LIBS hvp_frame_sources hvp_test_files opencv_imgcodecs opencv_videoio)
