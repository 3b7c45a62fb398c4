# hvp_add_gtest(NAME LABEL SOURCES... [LIBS ...])
#
# One test executable per part, discovered test by test so ctest runs each in its
# own process: a SystemC kernel cannot be elaborated twice in one process. Every
# test carries the label of the part it covers, so `ctest -L memory` runs one part.
function(hvp_add_gtest name label)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name}
    PROPERTIES LABELS ${label}
               ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE;SYSTEMC_MEMPOOL_DONT_USE=1"
    DISCOVERY_TIMEOUT 60)
endfunction()
