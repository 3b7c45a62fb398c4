# Locate SystemC 2.3 and TLM-2.0 through pkg-config and expose them as imported
# targets, so models only say `target_link_libraries(x PUBLIC SystemC::systemc)`.
#
# Debian's libsystemc-dev ships systemc.pc and tlm.pc but no CMake package.
# The library was built as C++17 and encodes that in a versioned symbol
# (sc_api_version_2_3_4_cxx201703L): every translation unit that includes
# <systemc> must be compiled with exactly -std=c++17, which the imported
# target enforces through its compile features and the top-level settings.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PC_SYSTEMC REQUIRED IMPORTED_TARGET systemc>=2.3)
pkg_check_modules(PC_TLM REQUIRED IMPORTED_TARGET tlm)

if(NOT TARGET SystemC::systemc)
  add_library(SystemC::systemc INTERFACE IMPORTED)
  target_link_libraries(SystemC::systemc INTERFACE PkgConfig::PC_SYSTEMC)
  target_compile_features(SystemC::systemc INTERFACE cxx_std_17)
  # sc_spawn is used by test benches and the firmware thread.
  target_compile_definitions(SystemC::systemc INTERFACE SC_INCLUDE_DYNAMIC_PROCESSES)
endif()
if(NOT TARGET SystemC::tlm)
  add_library(SystemC::tlm INTERFACE IMPORTED)
  target_link_libraries(SystemC::tlm INTERFACE SystemC::systemc PkgConfig::PC_TLM)
endif()

set(SystemC_VERSION ${PC_SYSTEMC_VERSION})
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SystemC REQUIRED_VARS PC_SYSTEMC_FOUND VERSION_VAR SystemC_VERSION)
