# Each folder is one static library `funsheet_<folder>`; its sources are globbed so that
# adding a file needs no CMake edit. Dependencies are listed here, pointing one way.
function(funsheet_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(_src)
    add_library(funsheet_${name} STATIC ${_src})
    target_include_directories(funsheet_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(funsheet_${name} PUBLIC ${M_DEPS})
  else()  # header-only so far
    add_library(funsheet_${name} INTERFACE)
    target_include_directories(funsheet_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(funsheet_${name} INTERFACE ${M_DEPS})
  endif()
endfunction()

funsheet_module(mesh DEPS Threads::Threads)
funsheet_module(io DEPS funsheet_mesh Exodus::exodus)
funsheet_module(dual DEPS funsheet_mesh)
funsheet_module(model DEPS funsheet_mesh CGAL::CGAL OpenMeshCore Gmsh::headers ${CMAKE_DL_LIBS})
funsheet_module(fundamental DEPS funsheet_dual funsheet_model)
funsheet_module(classify DEPS funsheet_model z3::libz3 nlohmann_json::nlohmann_json)
funsheet_module(ops DEPS funsheet_fundamental funsheet_io CGAL::CGAL Eigen3::Eigen TetGen::tet)
funsheet_module(generate DEPS funsheet_ops funsheet_classify funsheet_io TetGen::tet nlohmann_json::nlohmann_json)

# The CLI: one file per command (cmd_*.cpp), each registering itself (see cli/command.hpp).
file(GLOB _cli_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(funsheet ${_cli_src})
target_link_libraries(funsheet PRIVATE funsheet_generate funsheet_io CLI11::CLI11 nlohmann_json::nlohmann_json)
