# ABI checking support: liblinea.so always carries DWARF for the C ABI layer.
#
# abidw/abidiff (abigail-tools) read struct layouts and enum values from debug
# info, so the C API translation units are compiled with -g in every build
# type. Debug info does not change the generated code; it only makes the
# shared object larger (strip it when packaging). Included from the top-level
# CMakeLists.txt right after add_subdirectory(src); tests/abi/tests.cmake
# holds the checks themselves.
include_guard(GLOBAL)

option(LINEA_ABI_DEBUG_INFO "Compile the C API layer of liblinea with -g for ABI checks" ON)

if(LINEA_ABI_DEBUG_INFO AND TARGET linea AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(linea PRIVATE -g)
endif()

find_program(LINEA_ABIDW abidw DOC "abidw from abigail-tools (ABI baseline dumps)")
find_program(LINEA_ABIDIFF abidiff DOC "abidiff from abigail-tools (ABI comparison)")
mark_as_advanced(LINEA_ABIDW LINEA_ABIDIFF)
