hvp_add_gtest(e2e_tests e2e SOURCES e2e_test.cpp LIBS hvp_frame_source)
target_compile_definitions(e2e_tests PRIVATE HARRIS_VP="$<TARGET_FILE:harris-vp>" HARRIS_REF="$<TARGET_FILE:harris-ref>")
add_dependencies(e2e_tests harris-vp harris-ref)
