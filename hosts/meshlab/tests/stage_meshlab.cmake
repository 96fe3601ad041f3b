# Builds a private MeshLab tree in the build folder that loads the freshly built plug-in (run with cmake -P).
#
# MeshLab finds plug-ins only relative to its binary's real path
# (bin/../lib/x86_64-linux-gnu/meshlab/plugins), so the test copies
# meshlabserver into ROOT/bin, links MeshLab's own library and plug-ins
# beside it, and copies the new plug-in in: nothing is written to /usr.
#   -DSERVER=/usr/bin/meshlabserver -DMESHLAB_LIB_DIR=... -DPLUGIN=libfilter_linea.so -DROOT=<dir>
foreach(var SERVER MESHLAB_LIB_DIR PLUGIN ROOT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "stage_meshlab.cmake: -D${var}=... is required")
  endif()
endforeach()

set(lib_dir "${ROOT}/lib/x86_64-linux-gnu/meshlab")
file(MAKE_DIRECTORY "${ROOT}/bin" "${lib_dir}/plugins")
file(COPY "${SERVER}" DESTINATION "${ROOT}/bin" FOLLOW_SYMLINK_CHAIN)
file(CREATE_LINK "${MESHLAB_LIB_DIR}/libmeshlab-common.so" "${lib_dir}/libmeshlab-common.so" SYMBOLIC)
file(GLOB stock_plugins "${MESHLAB_LIB_DIR}/plugins/*.so")
foreach(plugin ${stock_plugins})
  get_filename_component(name "${plugin}" NAME)
  file(CREATE_LINK "${plugin}" "${lib_dir}/plugins/${name}" SYMBOLIC)
endforeach()
file(COPY "${PLUGIN}" DESTINATION "${lib_dir}/plugins")
