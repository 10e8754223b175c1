# drillsim_module(NAME <lib> DEPS <targets...>)
# A module is every .cpp below its folder (one concept per file; adding a file needs no CMake edit).
# A module with no sources yet is an INTERFACE library so that the layout can exist before the code.
function(drillsim_module)
  cmake_parse_arguments(M "" "NAME" "DEPS" ${ARGN})
  file(GLOB_RECURSE _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  if(_src)
    add_library(${M_NAME} STATIC ${_src})
    target_link_libraries(${M_NAME} PUBLIC ${M_DEPS})
  else()
    add_library(${M_NAME} INTERFACE)
    target_link_libraries(${M_NAME} INTERFACE ${M_DEPS})
  endif()
endfunction()
