hvp_add_gtest(block_ram_tests memory SYSTEMC SOURCES block_ram_test.cpp LIBS hvp_bram)
hvp_add_gtest(ddr2_tests memory SYSTEMC SOURCES ddr2_test.cpp LIBS hvp_memory)
hvp_add_gtest(mig_tests memory SYSTEMC SOURCES mig_test.cpp LIBS hvp_memory hvp_bus)
hvp_add_gtest(bus_tests memory SYSTEMC SOURCES bus_test.cpp LIBS hvp_bus hvp_bram)
