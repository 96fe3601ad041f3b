# Language bindings: every folder under bindings/ with a CMakeLists.txt is one binding over the C ABI.
file(GLOB LINEA_BINDING_DIRS LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(binding_dir ${LINEA_BINDING_DIRS})
  if(IS_DIRECTORY "${binding_dir}" AND EXISTS "${binding_dir}/CMakeLists.txt")
    add_subdirectory("${binding_dir}")
  endif()
endforeach()
