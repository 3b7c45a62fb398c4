# hvp_add_gtest(NAME LABEL [SYSTEMC] SOURCES... [LIBS ...])
#
# One test executable per part, discovered test by test so ctest runs each in its
# own process: a SystemC kernel cannot be elaborated twice in one process. Every
# test carries the label of the part it covers, so `ctest -L memory` runs one part.
#
# SYSTEMC: the suite simulates. libsystemc owns main() and calls sc_main(), which
# tests/common/sc_testing.cpp provides (it runs the GoogleTest tests), so such a
# suite links hvp_sc_testing instead of gtest_main.
function(hvp_add_gtest name label)
  cmake_parse_arguments(ARG "SYSTEMC" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  if(ARG_SYSTEMC)
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} hvp_sc_testing GTest::gtest)
  else()
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  endif()
  gtest_discover_tests(${name}
    PROPERTIES LABELS ${label}
               ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE;SYSTEMC_MEMPOOL_DONT_USE=1"
    DISCOVERY_TIMEOUT 60)
endfunction()
