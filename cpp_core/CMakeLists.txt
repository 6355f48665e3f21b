# The OpenCASCADE part is its own library so that no OCC header meets OpenMesh or pybind11.
add_library(geopat_occ STATIC
  src/occ/brep_input.cpp
  src/occ/brep_check.cpp
  src/occ/occ_surface.cpp
  src/occ/face_sizing.cpp
  src/occ/parameter_grid.cpp
  src/occ/brep_seed.cpp
  src/occ/shared_edges.cpp
  src/occ/tessellate.cpp
)
target_include_directories(geopat_occ PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(geopat_occ SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(geopat_occ PUBLIC Eigen3::Eigen
  PRIVATE TKernel TKMath TKG2d TKG3d TKGeomBase TKGeomAlgo TKBRep TKTopAlgo TKMesh)
target_compile_options(geopat_occ PRIVATE -Wall -Wextra)

add_library(geopat_core STATIC
  src/core/least_squares.cpp
  src/core/progress.cpp
  src/core/threads.cpp
  src/mesh/surface_mesh.cpp
  src/mesh/curvature.cpp
  src/mesh/mesh_io.cpp
  src/occ/occ_mesh.cpp
  src/mesh/primitives.cpp
  src/mesh/remesh.cpp
  src/mesh/decimate.cpp
  src/mesh/intrinsic_triangulation.cpp
  src/geodesic/trace.cpp
  src/geodesic/shortest_path.cpp
  src/geodesic/transport.cpp
  src/geodesic/darboux.cpp
  src/geodesic/jacobi.cpp
  src/geodesic/heat_distance.cpp
  src/pattern/spacing.cpp
  src/pattern/pattern.cpp
  src/pattern/parallel_transport.cpp
  src/pattern/border_rows.cpp
  src/pattern/evolution_steps.cpp
  src/pattern/evolution.cpp
  src/pattern/piecewise_evolution.cpp
  src/pattern/fit_geodesic.cpp
  src/pattern/level_set_energy.cpp
  src/pattern/level_curves.cpp
  src/pattern/level_set.cpp
  src/pattern/initial_fields.cpp
  src/pattern/geodesic_web.cpp
  src/pattern/vector_field.cpp
  src/pattern/segmentation.cpp
  src/panel/strips.cpp
  src/panel/binormal.cpp
  src/panel/tangent_developable.cpp
  src/panel/panel.cpp
  src/panel/trim.cpp
  src/panel/development.cpp
  src/panel/panel_quality.cpp
)
target_include_directories(geopat_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(geopat_core PRIVATE _USE_MATH_DEFINES)
target_link_libraries(geopat_core PUBLIC Eigen3::Eigen geopat_occ Threads::Threads PRIVATE OpenMeshCore OpenMeshTools NLopt::nlopt_cxx cholmod ${CMAKE_DL_LIBS})
target_compile_options(geopat_core PRIVATE -Wall -Wextra)

# GCC 12 (Debian 12) reports -Wmaybe-uninitialized inside OpenMesh 9's property vectors
# (PropertyT::push_back of a default VectorT) and an Eigen 2-vector, as inlined into the three
# sources that hold OpenMesh meshes; GCC 14 (Debian 13) and 16 (testing) with OpenMesh 11 report
# nothing there. Quiet on those files for GCC 12 and older only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set_source_files_properties(src/mesh/surface_mesh.cpp src/mesh/decimate.cpp src/mesh/remesh.cpp
                              PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
