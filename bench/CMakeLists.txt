# Google Benchmark programs; each prints its figures and, where it has one, its target.
# No colour codes when piped, no SystemC banner (bench_args.h, bench_memory.cpp's main).
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE harris_core hvp_imaging hvp_memory_sources benchmark::benchmark)
add_executable(bench_memory bench_memory.cpp)
target_link_libraries(bench_memory PRIVATE hvp_memory hvp_bus benchmark::benchmark)
add_executable(bench_registers bench_registers.cpp)
target_link_libraries(bench_registers PRIVATE hvp_harris_accel)
add_executable(bench_layout bench_layout.cpp)
target_link_libraries(bench_layout PRIVATE hvp_row_layout benchmark::benchmark)
add_executable(bench_png bench_png.cpp)
target_link_libraries(bench_png PRIVATE hvp_frame_output hvp_imaging harris_core benchmark::benchmark)
