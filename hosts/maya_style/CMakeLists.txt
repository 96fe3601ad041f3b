# The Maya-style host adapter: a stand-in Maya (host/) and the lineaSweep command plug-in over the C ABI (plugin/).

# The stand-in host plays Maya's part: its own mesh and curve types, the
# selection list, the command registry and the undo queue. It knows nothing of Linea.
file(GLOB MAYA_STYLE_HOST_SOURCES CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/host/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/host/maya/*.cpp")
add_library(linea_maya_style_host STATIC ${MAYA_STYLE_HOST_SOURCES})
target_include_directories(linea_maya_style_host PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/host")

# The plug-in links the public C API only (liblinea), never the core.
file(GLOB MAYA_STYLE_PLUGIN_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/plugin/*.cpp")
add_library(linea_maya_style_plugin STATIC ${MAYA_STYLE_PLUGIN_SOURCES})
target_include_directories(linea_maya_style_plugin PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/plugin")
target_link_libraries(linea_maya_style_plugin PUBLIC Linea::linea linea_maya_style_host)

if(LINEA_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB MAYA_STYLE_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.cpp")
  foreach(test_source ${MAYA_STYLE_TESTS})
    get_filename_component(test_name ${test_source} NAME_WE)
    add_executable(maya_style_${test_name} ${test_source})
    target_link_libraries(maya_style_${test_name} PRIVATE linea_maya_style_plugin GTest::gtest_main)
    target_include_directories(maya_style_${test_name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/tests")
    gtest_discover_tests(maya_style_${test_name} TEST_PREFIX "maya_style." DISCOVERY_TIMEOUT 60)
  endforeach()
endif()
