# Benchmarks: built by `make bench` only (not part of the default build that `make test` needs).
add_executable(geopat_bench EXCLUDE_FROM_ALL bench_trace.cpp)
target_link_libraries(geopat_bench PRIVATE geopat_core)
target_compile_definitions(geopat_bench PRIVATE GEOPAT_ROOF_BREP="${CMAKE_SOURCE_DIR}/Resources/examples/roof.brep")
add_executable(geopat_bench_level_set EXCLUDE_FROM_ALL bench_level_set.cpp)
target_link_libraries(geopat_bench_level_set PRIVATE geopat_core)
target_compile_definitions(geopat_bench_level_set PRIVATE GEOPAT_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
add_executable(geopat_bench_tessellate EXCLUDE_FROM_ALL bench_tessellate.cpp)
target_link_libraries(geopat_bench_tessellate PRIVATE geopat_core TKernel TKMath TKG3d TKBRep TKPrim TKTopAlgo TKMesh
                      TKFillet)
target_include_directories(geopat_bench_tessellate SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_compile_definitions(geopat_bench_tessellate PRIVATE GEOPAT_ROOF_BREP="${CMAKE_SOURCE_DIR}/Resources/examples/roof.brep"
  GEOPAT_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
