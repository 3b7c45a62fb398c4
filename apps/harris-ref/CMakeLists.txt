add_executable(harris-ref main.cpp)
target_link_libraries(harris-ref PRIVATE harris_core hvp_imaging Boost::program_options)
