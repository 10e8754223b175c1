# drillsim_core: units, config reading, HDF5 and JSON output, the surrogate table, progress, errors.
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(drillsim_core STATIC ${CORE_SOURCES})
target_include_directories(drillsim_core PUBLIC ${CMAKE_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(drillsim_core PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt nlohmann_json::nlohmann_json
                      ${HDF5_LIBRARIES} ${HDF5_CXX_LIBRARIES})
target_compile_definitions(drillsim_core PUBLIC ${HDF5_DEFINITIONS})
# Only version.cpp sees the revision, so a new commit or a dirty tree recompiles one file, not all of core.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/version.cpp PROPERTIES COMPILE_DEFINITIONS
  "DRILLSIM_GIT_REVISION=\"${DRILLSIM_GIT_REVISION}\";DRILLSIM_VERSION=\"${PROJECT_VERSION}\"")
