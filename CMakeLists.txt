cmake_minimum_required(VERSION 3.16)
# The version is written once, in the workbench's package.xml (FreeCAD's Addon Manager reads it).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/Workbench/package.xml GEOPAT_PACKAGE_XML)
string(REGEX MATCH "<version>([0-9.]+)</version>" _ "${GEOPAT_PACKAGE_XML}")
project(GeodesicPatterns VERSION ${CMAKE_MATCH_1} LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GEOPAT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GEOPAT_PYTHON "Build the pybind11 module and the workbench folder" ON)
option(GEOPAT_TESTS "Build the GoogleTest suite" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

if(GEOPAT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
find_package(OpenCASCADE REQUIRED)
find_package(Threads REQUIRED)
# the C++ flavour of nlopt (target NLopt::nlopt_cxx) has its own config folder on Debian
find_package(NLopt REQUIRED CONFIG HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx)
# CHOLMOD (SuiteSparse, Debian's libsuitesparse-dev): supernodal sparse Cholesky
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
add_library(cholmod INTERFACE)
target_include_directories(cholmod INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(cholmod INTERFACE ${CHOLMOD_LIBRARY})

add_subdirectory(cpp_core)
if(GEOPAT_PYTHON)
  add_subdirectory(bindings)
endif()
if(GEOPAT_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()
add_subdirectory(bench)
