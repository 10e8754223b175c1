# drillsim_dem: particles, contacts, parallel bonds, walls (engine/), and what is built on the
# engine: the cutter, fluid pressure, genesis, the UCS and cutting scenes, table sweeps.
# Depends on drillsim_core only.
drillsim_module(NAME drillsim_dem DEPS drillsim_core OpenMP::OpenMP_CXX)
# zlib reads the gzip-compressed packing of the standard benchmark (bench/data/settled_xyr.txt.gz).
find_package(ZLIB REQUIRED)
target_link_libraries(drillsim_dem PUBLIC ZLIB::ZLIB)

# The code versions that key the caches (code_version.hpp): hashes of the sources, taken at build
# time. The lists are globbed at configure time (CONFIGURE_DEPENDS: a new file reconfigures).
set(_d ${CMAKE_CURRENT_SOURCE_DIR})
set(_c ${CMAKE_SOURCE_DIR}/core)
file(GLOB _specimen_sources CONFIGURE_DEPENDS
     ${_d}/engine/*.cpp ${_d}/engine/*.hpp ${_d}/genesis/*.cpp ${_d}/genesis/*.hpp
     ${_d}/material/*.cpp ${_d}/material/*.hpp ${_c}/random.cpp ${_c}/random.hpp)
file(GLOB _run_sources CONFIGURE_DEPENDS
     ${_d}/cutting/*.cpp ${_d}/cutting/*.hpp ${_d}/sweep/*.cpp ${_d}/sweep/*.hpp
     ${_c}/time_profile.cpp ${_c}/time_profile.hpp ${_c}/steady_state.cpp ${_c}/steady_state.hpp)
list(APPEND _run_sources ${_specimen_sources})
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
string(REPLACE ";" "\n" _specimen_text "${_specimen_sources}")
string(REPLACE ";" "\n" _run_text "${_run_sources}")
file(CONFIGURE OUTPUT ${_gen}/specimen_sources.txt CONTENT "${_specimen_text}\n")
file(CONFIGURE OUTPUT ${_gen}/run_sources.txt CONTENT "${_run_text}\n")
add_custom_command(
  OUTPUT ${_gen}/code_version.cpp
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -DOUT=${_gen}/code_version.cpp
          -DSPECIMEN_LIST=${_gen}/specimen_sources.txt -DRUN_LIST=${_gen}/run_sources.txt
          -P ${CMAKE_SOURCE_DIR}/cmake/code_version.cmake
  DEPENDS ${_run_sources} ${CMAKE_SOURCE_DIR}/cmake/code_version.cmake
          ${_gen}/specimen_sources.txt ${_gen}/run_sources.txt
  COMMENT "Hashing the DEM sources (code versions of the caches)"
  VERBATIM)
target_sources(drillsim_dem PRIVATE ${_gen}/code_version.cpp)

# The batched contact and bond laws are vectorised by the compiler (engine/contact_batch.cpp, bond_batch.cpp): sqrt without the
# errno branch and selects that may evaluate both sides; neither option changes a rounded result.
set_source_files_properties(${_d}/engine/contact_batch.cpp ${_d}/engine/motion_batch.cpp ${_d}/engine/bond_batch.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
