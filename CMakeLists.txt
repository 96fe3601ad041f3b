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

find_package(OpenSubdiv 3.4 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

include(GNUInstallDirs)
add_subdirectory(src)
add_subdirectory(hosts)
add_subdirectory(bindings)
include(LineaAbi)

include(LineaInstall)

if(LINEA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LINEA_BUILD_DOCS)
  add_subdirectory(docs)
endif()
