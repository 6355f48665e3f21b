add_executable(geopat_bench bench_trace.cpp)
target_link_libraries(geopat_bench PRIVATE geopat_core)
target_compile_definitions(geopat_bench PRIVATE GEOPAT_ROOF_BREP="${CMAKE_SOURCE_DIR}/Resources/examples/roof.brep")
