# Example-based tests. spec/*.cpp: the paper's definitions on its own examples (label spec);
# spec/unit/*.cpp: components (label unit). Files are globbed: add a file, no CMake edit.
function(funsheet_test_suite target label)
  file(GLOB _src CONFIGURE_DEPENDS ${ARGN})
  if(NOT _src)
    return()
  endif()
  add_executable(${target} ${_src})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/spec ${PROJECT_SOURCE_DIR}/properties)
  target_compile_definitions(${target} PRIVATE
    FUNSHEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FUNSHEET_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    FUNSHEET_BIN="$<TARGET_FILE:funsheet>")
  target_link_libraries(${target} PRIVATE funsheet_generate GTest::gtest GTest::gtest_main
    nlohmann_json::nlohmann_json ${FUNSHEET_EXTRA_TEST_LIBS})
  add_dependencies(${target} funsheet)
  gtest_discover_tests(${target} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

funsheet_test_suite(spec_tests spec ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
funsheet_test_suite(unit_tests unit ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)

# Real clients (issue 13): Debian's meshio and Gmsh read every format funsheet writes, and
# funsheet reads what meshio writes. /usr/bin/python3 (Debian's modules); exit 77 = skipped,
# only when meshio, netCDF4 or gmsh cannot be imported (scripts/install-deps installs them).
add_test(NAME clients.meshio_gmsh
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/clients/meshio_gmsh_test.py
          $<TARGET_FILE:funsheet> ${PROJECT_SOURCE_DIR})
set_tests_properties(clients.meshio_gmsh PROPERTIES LABELS clients SKIP_RETURN_CODE 77 TIMEOUT 900)

# The refined meshes of curved parts against their models, measured by scripts/distance
# (numpy, scipy, Gmsh's OCC: independent of the projection that placed the nodes).
add_test(NAME clients.distance
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/clients/distance_test.py
          $<TARGET_FILE:funsheet> ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/../shared)
set_tests_properties(clients.distance PROPERTIES LABELS clients SKIP_RETURN_CODE 77 TIMEOUT 900)
