# The Python module for /usr/bin/python3, the interpreter FreeCAD embeds.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python FreeCAD embeds")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
set(PYBIND11_PYTHON_VERSION ${Python3_VERSION})
find_package(pybind11 CONFIG REQUIRED)

set(GEOPAT_MOD_DIR ${CMAKE_BINARY_DIR}/Mod/GeodesicPatterns)
pybind11_add_module(geopat module.cpp bind_mesh.cpp bind_geodesic.cpp bind_pattern.cpp bind_panel.cpp)
target_link_libraries(geopat PRIVATE geopat_core)
# pybind11 links with -flto, whose partitions GCC then compiles one after the other: use the cores.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_link_options(geopat PRIVATE -flto=auto)
endif()
target_compile_definitions(geopat PRIVATE GEOPAT_VERSION="${PROJECT_VERSION}")
set_target_properties(geopat PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${GEOPAT_MOD_DIR})

# The ready workbench folder: the same content the install copies.
# (the package is copied anew: a module moved or removed leaves no stale copy behind)
add_custom_target(workbench ALL
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${GEOPAT_MOD_DIR}/freecad
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_SOURCE_DIR}/Workbench ${GEOPAT_MOD_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_SOURCE_DIR}/Resources
          ${GEOPAT_MOD_DIR}/freecad/geodesic_patterns/Resources
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_SOURCE_DIR}/LICENSE ${GEOPAT_MOD_DIR}/LICENSE
  # the module's type stubs beside it (scripts/make_stubs.py; `make stubs` writes them again)
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/geopat.pyi ${GEOPAT_MOD_DIR}/geopat.pyi
  COMMENT "Assembling the workbench folder Mod/GeodesicPatterns"
  VERBATIM)
