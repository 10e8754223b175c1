# The drillsim executable: the command line, scene files, and the wiring of the modules
# (the only place that knows all of them).
file(GLOB_RECURSE APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER APP_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(drillsim_app STATIC ${APP_SOURCES})
target_link_libraries(drillsim_app PUBLIC drillsim_core drillsim_dem drillsim_bit drillsim_drillstring
                      OpenMP::OpenMP_CXX)
if(TARGET CLI11::CLI11)
  target_link_libraries(drillsim_app PUBLIC CLI11::CLI11)
endif()
target_compile_definitions(drillsim_app PUBLIC DRILLSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(MPI_CXX_FOUND)
  target_link_libraries(drillsim_app PUBLIC MPI::MPI_CXX)
  target_compile_definitions(drillsim_app PUBLIC DRILLSIM_HAVE_MPI=1)
endif()

add_executable(drillsim main.cpp)
target_link_libraries(drillsim PRIVATE drillsim_app)
set_target_properties(drillsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
