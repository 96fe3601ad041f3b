# The core library (static, internal), the C ABI shared library, and the CLI.
file(GLOB LINEA_CORE_SOURCES CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/core/*/*.cpp")
add_library(linea_core STATIC ${LINEA_CORE_SOURCES})
target_include_directories(linea_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(linea_core PUBLIC OpenSubdiv::osdCPU Eigen3::Eigen OpenMeshCore
                      nlohmann_json::nlohmann_json)
target_compile_options(linea_core PRIVATE -Wall -Wextra)

file(GLOB LINEA_CAPI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/capi/*.cpp")
add_library(linea SHARED ${LINEA_CAPI_SOURCES})
add_library(Linea::linea ALIAS linea)
target_include_directories(linea PUBLIC
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_compile_definitions(linea PRIVATE LINEA_BUILDING_LIBRARY)
target_compile_options(linea PRIVATE -Wall -Wextra)
target_link_libraries(linea PRIVATE linea_core)
set_target_properties(linea PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${LINEA_ABI_MAJOR}
  LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/capi/exports.map")
# The version script keeps every non-linea_* symbol (also from static code) local.
target_link_options(linea PRIVATE
  "-Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/capi/exports.map"
  "-Wl,--no-undefined")

add_subdirectory(cli)
