# meshlabserver runs the plug-in headless (Xvfb) on meshes and scripts the tests write, label "meshlab".
find_program(LINEA_XVFB_RUN xvfb-run)
find_package(Python3 COMPONENTS Interpreter)
if(NOT LINEA_XVFB_RUN OR NOT Python3_Interpreter_FOUND)
  message(STATUS "MeshLab plug-in tests: off (xvfb-run and python3 are needed)")
  return()
endif()

# A private MeshLab tree holding the plug-in, rebuilt whenever the plug-in is.
set(LINEA_MESHLAB_ROOT "${CMAKE_CURRENT_BINARY_DIR}/meshlab-root")
set(LINEA_MESHLAB_STAMP "${LINEA_MESHLAB_ROOT}/staged.stamp")
add_custom_command(OUTPUT "${LINEA_MESHLAB_STAMP}"
  COMMAND "${CMAKE_COMMAND}" -DSERVER=${LINEA_MESHLABSERVER} -DMESHLAB_LIB_DIR=${LINEA_MESHLAB_LIB_DIR}
          -DPLUGIN=$<TARGET_FILE:filter_linea> -DROOT=${LINEA_MESHLAB_ROOT}
          -P "${CMAKE_CURRENT_SOURCE_DIR}/stage_meshlab.cmake"
  COMMAND "${CMAKE_COMMAND}" -E touch "${LINEA_MESHLAB_STAMP}"
  DEPENDS filter_linea "${CMAKE_CURRENT_SOURCE_DIR}/stage_meshlab.cmake"
  COMMENT "Staging meshlabserver with the Linea plug-in in ${LINEA_MESHLAB_ROOT}")
add_custom_target(filter_linea_staged ALL DEPENDS "${LINEA_MESHLAB_STAMP}")

foreach(name sweep_rib closed_ring scale_and_direction bad_selection pattern refine insertion_level)
  add_test(NAME meshlab_${name}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py"
            --server "${LINEA_MESHLAB_ROOT}/bin/meshlabserver" --xvfb-run "${LINEA_XVFB_RUN}"
            --work "${CMAKE_CURRENT_BINARY_DIR}/${name}")
  set_tests_properties(meshlab_${name} PROPERTIES LABELS meshlab)
endforeach()
