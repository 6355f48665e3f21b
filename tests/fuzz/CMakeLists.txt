# libFuzzer harnesses (clang only: configure with CXX=clang++ and GEOPAT_FUZZ=ON; `make test-fuzz`).
# The core is built with -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists), each
# harness links libFuzzer's main.
set(GEOPAT_FUZZERS mesh_files mesh_arrays brep trace patterns panels)
foreach(name ${GEOPAT_FUZZERS})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE geopat_core)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzzers DEPENDS ${GEOPAT_FUZZERS_TARGETS})
foreach(name ${GEOPAT_FUZZERS})
  add_dependencies(fuzzers fuzz_${name})
endforeach()
