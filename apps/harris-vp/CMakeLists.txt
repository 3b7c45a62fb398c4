add_executable(harris-vp main.cpp run_report.cpp)
target_link_libraries(harris-vp PRIVATE hvp_board hvp_imaging Boost::program_options)
