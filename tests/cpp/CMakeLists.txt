find_package(GTest REQUIRED)
add_executable(geopat_tests
  test_surface_mesh.cpp
  test_occ.cpp
  test_trace.cpp
  test_shortest_path.cpp
  test_transport.cpp
  test_darboux.cpp
  test_jacobi.cpp
  test_heat_distance.cpp
  test_pattern.cpp
  test_level_set.cpp
  test_vector_field.cpp
  test_panels.cpp
)
target_link_libraries(geopat_tests PRIVATE geopat_core GTest::gtest_main)
target_compile_definitions(geopat_tests PRIVATE GEOPAT_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
  GEOPAT_RESOURCES="${CMAKE_SOURCE_DIR}/Resources")
target_include_directories(geopat_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(geopat_tests PRIVATE TKernel TKMath TKG3d TKBRep TKPrim TKTopAlgo TKFillet)
include(GoogleTest)
gtest_discover_tests(geopat_tests DISCOVERY_TIMEOUT 60)
