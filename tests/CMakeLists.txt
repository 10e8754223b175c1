# One GoogleTest executable per module: tests/<module>/*.cpp -> test_<module>.
# Tests are named after the law or behaviour they check (see docs/testing.md).
find_package(GTest REQUIRED)
include(GoogleTest)

function(drillsim_test_suite name dir)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT _src)
    return()
  endif()
  add_executable(${name} ${_src})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE DRILLSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             DRILLSIM_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${dir})
endfunction()

drillsim_test_suite(test_core core drillsim_core)
drillsim_test_suite(test_dem dem drillsim_dem)
drillsim_test_suite(test_bit bit drillsim_bit)
drillsim_test_suite(test_drillstring drillstring drillsim_drillstring)
drillsim_test_suite(test_app app drillsim_app)

# Command-line tests run the real executable.
if(TARGET test_app)
  add_dependencies(test_app drillsim)
endif()
