# Host adapters: every folder under hosts/ with a CMakeLists.txt is one adapter over the C ABI.
file(GLOB LINEA_HOST_DIRS LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(host_dir ${LINEA_HOST_DIRS})
  if(IS_DIRECTORY "${host_dir}" AND EXISTS "${host_dir}/CMakeLists.txt")
    add_subdirectory("${host_dir}")
  endif()
endforeach()
