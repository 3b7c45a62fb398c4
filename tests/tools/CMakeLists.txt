# tools/hvp-sweep on a LocalCluster over the loopback interface, checked against single
# harris-vp runs of the same points. Debian's python3 has the Dask, pandas and matplotlib
# packages scripts/setup.sh installs (another python3 on PATH may not).
find_program(HVP_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME hvp_sweep_tests
  COMMAND ${HVP_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_hvp_sweep.py -v)
hvp_sanitizer_env_without_leaks(sanitizer_env)  # the Dask workers' harris-vp processes inherit it
set(sweep_env "HARRIS_VP=$<TARGET_FILE:harris-vp>" "HVP_SWEEP=${PROJECT_SOURCE_DIR}/tools/hvp-sweep"
  "SC_COPYRIGHT_MESSAGE=DISABLE" ${sanitizer_env})
set_tests_properties(hvp_sweep_tests PROPERTIES LABELS tools
  ENVIRONMENT "${sweep_env}"
  TIMEOUT 900)
# bench/bench_vp.sh (the speed goal's measure): its summary's interval and verdict, and a
# short run of the script against this build.
add_test(NAME bench_vp_tests
  COMMAND ${HVP_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_bench_vp.py -v)
set_tests_properties(bench_vp_tests PROPERTIES LABELS tools
  ENVIRONMENT "HVP_SOURCE_DIR=${PROJECT_SOURCE_DIR};BUILD_DIR=${PROJECT_BINARY_DIR};${sanitizer_env}"
  TIMEOUT 900)
