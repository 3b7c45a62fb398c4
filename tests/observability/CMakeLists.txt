find_package(nlohmann_json 3 REQUIRED)  # report.json, read as JSON
# harris-vp --record: the SQLite database answers the documented queries as report.json does.
hvp_add_gtest(recording_tests observability RUNS_SYSTEMC_PROGRAMS SOURCES recording_test.cpp sqlite_query.cpp
  LIBS hvp_test_files nlohmann_json::nlohmann_json PkgConfig::SQLITE3)
target_compile_definitions(recording_tests PRIVATE HARRIS_VP="$<TARGET_FILE:harris-vp>")
add_dependencies(recording_tests harris-vp)
# tools/hvp-plot turns a recording into PNGs (Debian's Python 3 and python3-matplotlib).
hvp_add_gtest(hvp_plot_tests tools RUNS_SYSTEMC_PROGRAMS SOURCES hvp_plot_test.cpp sqlite_query.cpp
  LIBS hvp_test_files nlohmann_json::nlohmann_json PkgConfig::SQLITE3)
target_compile_definitions(hvp_plot_tests PRIVATE HARRIS_VP="$<TARGET_FILE:harris-vp>"
  HVP_PLOT="${PROJECT_SOURCE_DIR}/tools/hvp-plot")
add_dependencies(hvp_plot_tests harris-vp)
