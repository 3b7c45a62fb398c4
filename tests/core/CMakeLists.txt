hvp_add_gtest(core_tests core SOURCES placeholder.cpp LIBS harris_core hvp_imaging)
