# Linea samples: numbered tutorials, one C file and one main() each (07 is Python), built
# against an installed Linea package.
#   cmake -S samples -B build-samples -DCMAKE_PREFIX_PATH=<linea prefix>
cmake_minimum_required(VERSION 3.16)
project(LineaSamples C)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)

find_package(Linea REQUIRED)

file(GLOB LINEA_SAMPLE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.c")
foreach(sample_source ${LINEA_SAMPLE_SOURCES})
  get_filename_component(sample_name ${sample_source} NAME_WE)
  add_executable(${sample_name} ${sample_source})
  target_link_libraries(${sample_name} PRIVATE Linea::linea)
  if(UNIX)
    target_link_libraries(${sample_name} PRIVATE m) # cos, sin, hypot
  endif()
  if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${sample_name} PRIVATE -Wall -Wextra -pedantic)
  endif()
endforeach()
