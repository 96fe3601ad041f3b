# Install rules and the find_package(Linea) / pkg-config packages of the C ABI library.
#
# Installs liblinea.so (with its SONAME symlinks), include/linea/linea.h,
# lib/cmake/Linea/{LineaTargets,LineaConfig,LineaConfigVersion}.cmake giving
# the imported target Linea::linea, lib/pkgconfig/linea.pc, and the `linea`
# command when the CLI target exists. The library's own dependencies
# (OpenSubdiv, OpenMesh, Eigen, ...) are PRIVATE: consumers never find them.
include(CMakePackageConfigHelpers)

set(LINEA_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/Linea"
    CACHE STRING "Where LineaConfig.cmake is installed, relative to the prefix")
set(LINEA_INSTALL_PKGCONFIGDIR "${CMAKE_INSTALL_LIBDIR}/pkgconfig"
    CACHE STRING "Where linea.pc is installed, relative to the prefix")
mark_as_advanced(LINEA_INSTALL_CMAKEDIR LINEA_INSTALL_PKGCONFIGDIR)

install(TARGETS linea EXPORT LineaTargets
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
          COMPONENT Linea_Runtime
          NAMELINK_COMPONENT Linea_Development
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT Linea_Development
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT Linea_Runtime)
install(FILES "${PROJECT_SOURCE_DIR}/include/linea/linea.h"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/linea"
  COMPONENT Linea_Development)

install(EXPORT LineaTargets
  NAMESPACE Linea::
  FILE LineaTargets.cmake
  DESTINATION "${LINEA_INSTALL_CMAKEDIR}"
  COMPONENT Linea_Development)

configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/LineaConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/cmake/LineaConfig.cmake"
  INSTALL_DESTINATION "${LINEA_INSTALL_CMAKEDIR}")
# The ABI major version is the compatibility promise, as in the SONAME.
write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/cmake/LineaConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMajorVersion)
install(FILES
  "${PROJECT_BINARY_DIR}/cmake/LineaConfig.cmake"
  "${PROJECT_BINARY_DIR}/cmake/LineaConfigVersion.cmake"
  DESTINATION "${LINEA_INSTALL_CMAKEDIR}"
  COMPONENT Linea_Development)

# linea.pc is relocatable: every path is relative to the .pc file itself, so
# `cmake --install --prefix <anywhere>` gives a working file.
if(IS_ABSOLUTE "${LINEA_INSTALL_PKGCONFIGDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}"
   OR IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(LINEA_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  set(LINEA_PC_LIBDIR "${CMAKE_INSTALL_FULL_LIBDIR}")
  set(LINEA_PC_INCLUDEDIR "${CMAKE_INSTALL_FULL_INCLUDEDIR}")
else()
  file(RELATIVE_PATH _linea_pc_up "/prefix/${LINEA_INSTALL_PKGCONFIGDIR}" "/prefix")
  string(REGEX REPLACE "/$" "" _linea_pc_up "${_linea_pc_up}")
  set(LINEA_PC_PREFIX "\${pcfiledir}/${_linea_pc_up}")
  set(LINEA_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
  set(LINEA_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
configure_file("${CMAKE_CURRENT_LIST_DIR}/linea.pc.in" "${PROJECT_BINARY_DIR}/linea.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/linea.pc"
  DESTINATION "${LINEA_INSTALL_PKGCONFIGDIR}"
  COMPONENT Linea_Development)

# The `linea` command (src/cli), when it is part of this build.
if(TARGET linea_cli)
  get_target_property(_linea_cli_rpath linea_cli INSTALL_RPATH)
  if(NOT _linea_cli_rpath)
    # Finds liblinea.so next to it in <prefix>/lib when it links the shared library.
    file(RELATIVE_PATH _linea_bin_to_lib "/prefix/${CMAKE_INSTALL_BINDIR}"
         "/prefix/${CMAKE_INSTALL_LIBDIR}")
    set_target_properties(linea_cli PROPERTIES INSTALL_RPATH "$ORIGIN/${_linea_bin_to_lib}")
  endif()
  install(TARGETS linea_cli
    RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}"
    COMPONENT Linea_Runtime)
endif()
