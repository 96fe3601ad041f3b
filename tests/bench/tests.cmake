# Google Benchmark programs (LINEA_BUILD_BENCHMARKS=ON), one per
# tests/bench/bench_*.cpp, each linking Linea's C ABI as a host does.
# Included from tests/CMakeLists.txt; `make bench` builds `benchmarks` and runs
# ${CMAKE_BINARY_DIR}/tests/bench/bench_*. docs/performance.md has the figures.
if(LINEA_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)

  add_custom_target(benchmarks)
  file(GLOB LINEA_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_LIST_DIR}/bench_*.cpp")
  foreach(bench_source ${LINEA_BENCH_SOURCES})
    get_filename_component(bench_name ${bench_source} NAME_WE)
    add_executable(${bench_name} ${bench_source})
    target_link_libraries(${bench_name} PRIVATE Linea::linea benchmark::benchmark)
    target_compile_options(${bench_name} PRIVATE -Wall -Wextra)
    target_include_directories(${bench_name} PRIVATE "${CMAKE_CURRENT_LIST_DIR}/..")
    set_target_properties(${bench_name} PROPERTIES
      RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests/bench")
    add_dependencies(benchmarks ${bench_name})
  endforeach()

  # bench_refine compares Linea with the libraries it stands on, used directly.
  if(TARGET bench_refine)
    target_link_libraries(bench_refine PRIVATE OpenSubdiv::osdCPU OpenMeshCore OpenMeshTools)
    # OpenMesh's VectorT leaves its coordinates uninitialised by design: GCC 12 warns in its headers.
    target_compile_options(bench_refine PRIVATE -Wno-maybe-uninitialized)
  endif()
  # bench_fdm times the core's FDM and character-line code, which the C ABI does not expose.
  if(TARGET bench_fdm)
    target_link_libraries(bench_fdm PRIVATE linea_core)
  endif()
endif()
