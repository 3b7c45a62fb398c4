find_package(nlohmann_json 3 REQUIRED)
# What a run writes and shows (the --out folder, each frame's files, the progress
# line), as a library of its own so that tests/e2e/outputs_test.cpp drives it too.
add_library(harris_vp_outputs STATIC output_folder.cpp frame_outputs.cpp progress_line.cpp)
target_include_directories(harris_vp_outputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(harris_vp_outputs PUBLIC hvp_display hvp_firmware hvp_frame_output hvp_imaging)
# How SystemC's reports reach the user (logging.h), also used by tests/e2e/report_handler_test.cpp.
add_library(harris_vp_logging STATIC logging.cpp)
target_include_directories(harris_vp_logging PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(harris_vp_logging PUBLIC SystemC::systemc)
add_executable(harris-vp main.cpp host_memory.cpp options.cpp preflight.cpp run_report.cpp system_report.cpp stop_signals.cpp board_params.cpp input_hashes.cpp timeline.cpp vcd_signals.cpp
                         recording.cpp window_counters.cpp)
target_link_libraries(harris-vp PRIVATE harris_vp_logging harris_vp_outputs hvp_board hvp_firmware hvp_frame_sources hvp_imaging hvp_config hvp_build_info Boost::program_options
                                        nlohmann_json::nlohmann_json PkgConfig::SQLITE3)
