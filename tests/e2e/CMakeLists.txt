find_package(nlohmann_json 3 REQUIRED)  # the tests read report.json as JSON, not by regular expressions
hvp_add_gtest(e2e_tests e2e SOURCES e2e_test.cpp LIBS hvp_memory_sources opencv_imgcodecs hvp_test_files nlohmann_json::nlohmann_json)
target_compile_definitions(e2e_tests PRIVATE HARRIS_VP="$<TARGET_FILE:harris-vp>" HARRIS_REF="$<TARGET_FILE:harris-ref>")
add_dependencies(e2e_tests harris-vp harris-ref)
hvp_add_gtest(timing_tests e2e SOURCES timing_test.cpp LIBS hvp_test_files nlohmann_json::nlohmann_json)
target_compile_definitions(timing_tests PRIVATE HARRIS_VP="$<TARGET_FILE:harris-vp>")
add_dependencies(timing_tests harris-vp)
hvp_add_gtest(modes_tests e2e SOURCES modes_test.cpp LIBS hvp_test_files)
target_compile_definitions(modes_tests PRIVATE HARRIS_VP="$<TARGET_FILE:harris-vp>" HARRIS_REF="$<TARGET_FILE:harris-ref>")
add_dependencies(modes_tests harris-vp harris-ref)
hvp_add_gtest(outputs_tests e2e SYSTEMC SOURCES outputs_test.cpp
  LIBS harris_vp_outputs hvp_memory_sources opencv_imgcodecs hvp_test_files nlohmann_json::nlohmann_json)
target_compile_definitions(outputs_tests PRIVATE HARRIS_VP="$<TARGET_FILE:harris-vp>")
add_dependencies(outputs_tests harris-vp)
# Nothing in the test calls into sc_testing.cpp, whose sc_main libsystemc's main() needs.
target_link_options(outputs_tests PRIVATE "LINKER:--undefined=sc_main")
hvp_add_gtest(cli_tests e2e SOURCES cli_test.cpp ../observability/sqlite_query.cpp
  LIBS hvp_memory_sources opencv_imgcodecs hvp_test_files nlohmann_json::nlohmann_json PkgConfig::SQLITE3)
target_include_directories(cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../observability)
target_compile_definitions(cli_tests PRIVATE HARRIS_VP="$<TARGET_FILE:harris-vp>")
add_dependencies(cli_tests harris-vp)
# The report handler harris-vp installs, built from its source, in simulations of its own.
hvp_add_gtest(report_handler_tests e2e SYSTEMC SOURCES report_handler_test.cpp LIBS harris_vp_logging)
# Nothing here calls into hvp_sc_testing but its sc_main (which runs the tests): pull it in.
target_link_options(report_handler_tests PRIVATE -Wl,--undefined=sc_main)
# report.json's FPGA resource estimate for each architecture, as harris-vp writes it.
hvp_add_gtest(resources_e2e_tests e2e SOURCES resources_test.cpp LIBS hvp_test_files nlohmann_json::nlohmann_json)
target_compile_definitions(resources_e2e_tests PRIVATE HARRIS_VP="$<TARGET_FILE:harris-vp>")
add_dependencies(resources_e2e_tests harris-vp)
# harris-vp --timeline: the trace-event JSON loads, nests, flows and agrees with report.json.
hvp_add_gtest(timeline_tests e2e SOURCES timeline_test.cpp LIBS hvp_test_files nlohmann_json::nlohmann_json)
target_compile_definitions(timeline_tests PRIVATE HARRIS_VP="$<TARGET_FILE:harris-vp>")
add_dependencies(timeline_tests harris-vp)
hvp_add_gtest(params_tests e2e SOURCES params_test.cpp LIBS opencv_imgcodecs hvp_test_files nlohmann_json::nlohmann_json)
target_compile_definitions(params_tests PRIVATE HARRIS_VP="$<TARGET_FILE:harris-vp>" SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(params_tests harris-vp)
# sensor.resolution=qvga end to end against harris-ref --qvga.
hvp_add_gtest(qvga_e2e_tests e2e SOURCES qvga_test.cpp LIBS hvp_pixels opencv_imgcodecs hvp_test_files nlohmann_json::nlohmann_json)
target_compile_definitions(qvga_e2e_tests PRIVATE HARRIS_VP="$<TARGET_FILE:harris-vp>" HARRIS_REF="$<TARGET_FILE:harris-ref>")
add_dependencies(qvga_e2e_tests harris-vp harris-ref)
# accel.coord_capacity and the feeding BR counts, end to end.
hvp_add_gtest(structure_params_tests e2e SOURCES structure_params_test.cpp LIBS hvp_test_files nlohmann_json::nlohmann_json)
target_compile_definitions(structure_params_tests PRIVATE HARRIS_VP="$<TARGET_FILE:harris-vp>" HARRIS_REF="$<TARGET_FILE:harris-ref>")
add_dependencies(structure_params_tests harris-vp harris-ref)
# fw.pipeline=overlap as a 30 fps system: report.json's `system`, drops, corners, interference.
hvp_add_gtest(pipeline_tests e2e SOURCES pipeline_test.cpp LIBS hvp_test_files nlohmann_json::nlohmann_json)
target_compile_definitions(pipeline_tests PRIVATE HARRIS_VP="$<TARGET_FILE:harris-vp>")
add_dependencies(pipeline_tests harris-vp)
# Seeded random configurations: timing and structure never change the corners; refusals are one line.
hvp_add_gtest(random_configs_tests e2e SOURCES random_configs_test.cpp LIBS hvp_test_files nlohmann_json::nlohmann_json)
target_compile_definitions(random_configs_tests PRIVATE HARRIS_VP="$<TARGET_FILE:harris-vp>")
add_dependencies(random_configs_tests harris-vp)
