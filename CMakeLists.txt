# Linea: styling features on subdivision surfaces behind a stable C ABI.
cmake_minimum_required(VERSION 3.16)
project(Linea VERSION 0.1.0 LANGUAGES C CXX
  DESCRIPTION "Styling features on subdivision and B-spline surfaces")

set(LINEA_ABI_MAJOR ${PROJECT_VERSION_MAJOR})
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(LINEA_BUILD_TESTS "Build the test suite" ON)
option(LINEA_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(LINEA_BUILD_DOCS "Build the Doxygen reference (and test it)" ON)
option(LINEA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LINEA_FUZZ "Build the libFuzzer targets of tests/fuzz (ASan+UBSan; CC=clang CXX=clang++)" OFF)
option(LINEA_TSAN "Build with ThreadSanitizer" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Only linea_* leaves the shared object: everything is hidden unless exported.
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

find_program(LINEA_CCACHE ccache)
if(LINEA_CCACHE)
  set(CMAKE_C_COMPILER_LAUNCHER ${LINEA_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${LINEA_CCACHE})
endif()

if(LINEA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# Every library is instrumented for coverage; only the fuzz targets link libFuzzer's main.
if(LINEA_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(LINEA_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
# clang puts its sanitizer runtimes into executables only; liblinea.so (linked with
# --no-undefined) takes the shared runtime, found through an rpath. (clang 14's shared
# TSan runtime crashes at start-up when loaded after libstdc++: build LINEA_TSAN with g++.)
if(LINEA_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-runtime-dir
                  OUTPUT_VARIABLE LINEA_CLANG_RUNTIME_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
  add_link_options(-shared-libsan "-Wl,-rpath,${LINEA_CLANG_RUNTIME_DIR}")
endif()

find_package(OpenSubdiv 3.4 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

include(GNUInstallDirs)
# Before any folder adds tests: hosts/ and bindings/ register tests of their own.
if(LINEA_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(src)
add_subdirectory(hosts)
add_subdirectory(bindings)
include(LineaAbi)

include(LineaInstall)

if(LINEA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(LINEA_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(LINEA_BUILD_DOCS)
  add_subdirectory(docs)
endif()
