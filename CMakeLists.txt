cmake_minimum_required(VERSION 3.25)
project(funsheet VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FUNSHEET_BUILD_TESTS "Build spec/ and properties/ test suites" ON)
option(FUNSHEET_FUZZ "Build libFuzzer targets (needs clang)" OFF)

# ---- Dependencies (all Debian packages; see README's dependency table) ----
find_package(CGAL 5.5 REQUIRED)                  # libcgal-dev
find_package(OpenMesh CONFIG REQUIRED)           # libopenmesh-dev
find_package(nlohmann_json 3 REQUIRED)           # nlohmann-json3-dev
find_package(Eigen3 3.4 CONFIG REQUIRED)         # libeigen3-dev
find_package(CLI11 CONFIG REQUIRED)              # libcli11-dev
find_package(Z3 CONFIG QUIET)                    # libz3-dev
if(NOT Z3_FOUND)
  find_path(Z3_INCLUDE_DIR z3++.h REQUIRED)
  find_library(Z3_LIBRARY NAMES z3 REQUIRED)
  add_library(z3::libz3 UNKNOWN IMPORTED)
  set_target_properties(z3::libz3 PROPERTIES IMPORTED_LOCATION "${Z3_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${Z3_INCLUDE_DIR}")
endif()
# TetGen ships no CMake config (libtet1.5-dev).
find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
find_library(TETGEN_LIBRARY NAMES tet REQUIRED)
add_library(TetGen::tet UNKNOWN IMPORTED)
set_target_properties(TetGen::tet PROPERTIES IMPORTED_LOCATION "${TETGEN_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${TETGEN_INCLUDE_DIR}"
  INTERFACE_COMPILE_DEFINITIONS TETLIBRARY)
# Gmsh 4.8 with OpenCASCADE (libgmsh-dev): CAD parts (STEP, IGES, BREP). Only its C API
# header is used at build time: the library is loaded at run time (src/model/gmsh_api.hpp).
find_path(GMSH_INCLUDE_DIR gmshc.h REQUIRED)
add_library(Gmsh::headers INTERFACE IMPORTED)
set_target_properties(Gmsh::headers PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${GMSH_INCLUDE_DIR}")
# Exodus II (libexodusii-dev) on netCDF (libnetcdf-dev): no CMake config either.
find_path(EXODUS_INCLUDE_DIR exodusII.h REQUIRED)
find_library(EXODUS_LIBRARY NAMES exoIIv2c REQUIRED)
find_library(NETCDF_LIBRARY NAMES netcdf REQUIRED)
add_library(Exodus::exodus UNKNOWN IMPORTED)
set_target_properties(Exodus::exodus PROPERTIES IMPORTED_LOCATION "${EXODUS_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${EXODUS_INCLUDE_DIR}"
  INTERFACE_LINK_LIBRARIES "${NETCDF_LIBRARY}")
find_package(Threads REQUIRED)
if(FUNSHEET_BUILD_TESTS)
  find_package(GTest REQUIRED)                   # libgtest-dev
  find_package(rapidcheck CONFIG REQUIRED)       # librapidcheck-dev
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# One static library per concern; dependencies point one way:
#   mesh <- io, dual <- fundamental <- ops <- generate <- cli
#   mesh <- model <- classify <- generate
add_subdirectory(src)

if(FUNSHEET_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
  add_subdirectory(spec)
  add_subdirectory(properties)
endif()
