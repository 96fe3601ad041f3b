# The MeshLab filter plug-in (libfilter_linea.so) over the C ABI, its install rule and its meshlabserver tests.
#
# Built against the Debian package of MeshLab 2020.09: its libmeshlab-common.so
# and the headers of its source package (scripts/fetch-meshlab-source.sh puts
# them in the cache). ON by default when both are there.

set(LINEA_MESHLAB_LIB_DIR "/usr/lib/x86_64-linux-gnu/meshlab"
    CACHE PATH "Where MeshLab's libmeshlab-common.so and plugins/ are")
if(DEFINED ENV{LINEA_MESHLAB_SOURCE_DIR})
  set(_linea_meshlab_src_default "$ENV{LINEA_MESHLAB_SOURCE_DIR}")
elseif(DEFINED ENV{XDG_CACHE_HOME})
  set(_linea_meshlab_src_default "$ENV{XDG_CACHE_HOME}/linea/meshlab-src")
else()
  set(_linea_meshlab_src_default "$ENV{HOME}/.cache/linea/meshlab-src")
endif()
set(LINEA_MESHLAB_SOURCE_DIR "${_linea_meshlab_src_default}"
    CACHE PATH "MeshLab's unpacked source package (scripts/fetch-meshlab-source.sh)")

find_library(LINEA_MESHLAB_COMMON meshlab-common PATHS "${LINEA_MESHLAB_LIB_DIR}" NO_DEFAULT_PATH)
find_program(LINEA_MESHLABSERVER meshlabserver)
find_package(Qt5 5.15 QUIET COMPONENTS Core Gui Widgets OpenGL Xml)
find_package(GLEW QUIET)

set(_linea_meshlab_missing "")
if(NOT LINEA_MESHLAB_COMMON)
  list(APPEND _linea_meshlab_missing "libmeshlab-common.so in ${LINEA_MESHLAB_LIB_DIR} (package meshlab)")
endif()
if(NOT EXISTS "${LINEA_MESHLAB_SOURCE_DIR}/src/common/interfaces.h")
  list(APPEND _linea_meshlab_missing "MeshLab's headers in ${LINEA_MESHLAB_SOURCE_DIR} (scripts/fetch-meshlab-source.sh)")
endif()
if(NOT Qt5_FOUND)
  list(APPEND _linea_meshlab_missing "Qt 5 (qtbase5-dev libqt5opengl5-dev)")
endif()
if(NOT GLEW_FOUND)
  list(APPEND _linea_meshlab_missing "GLEW (libglew-dev)")
endif()
# MeshLab loads the plug-in into its own uninstrumented process.
if(LINEA_SANITIZE OR LINEA_TSAN OR LINEA_FUZZ)
  list(APPEND _linea_meshlab_missing "a build without sanitizers")
endif()

if(_linea_meshlab_missing)
  set(_linea_meshlab_default OFF)
else()
  set(_linea_meshlab_default ON)
endif()
# Follows what is found until someone sets it: a build folder configured
# before scripts/install-deps.sh fetched the headers turns ON once they are there.
if(NOT DEFINED LINEA_BUILD_MESHLAB_PLUGIN OR
   (DEFINED _LINEA_MESHLAB_PLUGIN_FOUND AND LINEA_BUILD_MESHLAB_PLUGIN STREQUAL _LINEA_MESHLAB_PLUGIN_FOUND))
  set(LINEA_BUILD_MESHLAB_PLUGIN ${_linea_meshlab_default} CACHE BOOL
      "Build the MeshLab 2020.09 filter plug-in (hosts/meshlab)" FORCE)
endif()
set(_LINEA_MESHLAB_PLUGIN_FOUND ${_linea_meshlab_default} CACHE INTERNAL "What the last configure found")
if(NOT LINEA_BUILD_MESHLAB_PLUGIN)
  if(_linea_meshlab_missing)
    string(REPLACE ";" ", " _linea_meshlab_why "${_linea_meshlab_missing}")
    message(STATUS "MeshLab plug-in: off (missing: ${_linea_meshlab_why}); scripts/install-deps.sh installs it")
  else()
    message(STATUS "MeshLab plug-in: off (LINEA_BUILD_MESHLAB_PLUGIN=OFF)")
  endif()
  return()
endif()
if(_linea_meshlab_missing)
  string(REPLACE ";" ", " _linea_meshlab_why "${_linea_meshlab_missing}")
  message(FATAL_ERROR "LINEA_BUILD_MESHLAB_PLUGIN is ON but this is missing: ${_linea_meshlab_why}")
endif()
message(STATUS "MeshLab plug-in: on (headers from ${LINEA_MESHLAB_SOURCE_DIR})")

add_library(filter_linea MODULE
  filter_linea.cpp layer_polygons.cpp selection_path.cpp sweep_parameters.cpp)
set_target_properties(filter_linea PROPERTIES
  AUTOMOC ON
  # MeshLab 2020.09 is C++14 code; Debian built it with float scalars.
  CXX_STANDARD 14
  CXX_VISIBILITY_PRESET default
  VISIBILITY_INLINES_HIDDEN OFF
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
  # Installed next to MeshLab's own plug-ins, it finds liblinea.so where `cmake --install` puts it.
  INSTALL_RPATH "${CMAKE_INSTALL_FULL_LIBDIR}")
target_compile_definitions(filter_linea PRIVATE MESHLAB_SCALAR=float)
target_include_directories(filter_linea SYSTEM PRIVATE
  "${LINEA_MESHLAB_SOURCE_DIR}/src" "${LINEA_MESHLAB_SOURCE_DIR}/vcglib")
target_compile_options(filter_linea PRIVATE -Wall)
target_link_libraries(filter_linea PRIVATE linea "${LINEA_MESHLAB_COMMON}"
  Qt5::Core Qt5::Gui Qt5::Widgets Qt5::OpenGL Qt5::Xml GLEW::GLEW Eigen3::Eigen)
target_link_options(filter_linea PRIVATE "-Wl,--no-undefined")

# `sudo cmake --install build --component Linea_MeshLab`: liblinea and the
# plug-in in MeshLab's plug-in folder (the only place MeshLab looks). Not
# part of a plain `cmake --install`, which must not write outside its prefix.
install(TARGETS linea
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT Linea_MeshLab NAMELINK_SKIP EXCLUDE_FROM_ALL)
install(TARGETS filter_linea
  LIBRARY DESTINATION "${LINEA_MESHLAB_LIB_DIR}/plugins" COMPONENT Linea_MeshLab EXCLUDE_FROM_ALL)
if(LINEA_BUILD_TESTS AND LINEA_MESHLABSERVER)
  add_subdirectory(tests)
endif()
