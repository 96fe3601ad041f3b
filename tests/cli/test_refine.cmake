# cli.refine: `linea refine` of the cube: 6 quads become 6 * 4^N, in every output format.
include("${CMAKE_CURRENT_LIST_DIR}/cli_check.cmake")
linea_check_fresh_work_dir()
set(cube "${DATA_DIR}/cube.obj")

linea_check(obj_level2 ARGS refine "${cube}" -o cube2.obj --levels 2
  STDOUT "level 2: 98 vertices, 96 faces" "wrote cube2.obj")
if(EXISTS "${WORK_DIR}/cube2.obj")
  linea_obj_face_count("${WORK_DIR}/cube2.obj" faces)
  if(NOT faces EQUAL 96)
    linea_check_fail(obj_level2_faces "cube2.obj has ${faces} faces, expected 96")
  endif()
endif()

# The refined OBJ reads back as a closed genus-0 quad mesh.
linea_check(reread ARGS info cube2.obj
  STDOUT "\n  faces: +96\n" "\n  euler characteristic: +2\n" "\n  genus: +0\n"
         "\n  non-quad faces: +0\n")

linea_check(level0 ARGS refine "${cube}" -o cube0.obj --levels 0 STDOUT "level 0: 8 vertices")
linea_check(bilinear_off ARGS refine "${cube}" -o cube1.off -l 1 --scheme bilinear
  --boundary none STDOUT "level 1: 26 vertices, 24 faces")
linea_check(ply ARGS refine "${cube}" -o cube1.ply -l 1)
linea_check(stl ARGS refine "${cube}" -o cube1.stl -l 1)
foreach(file cube0.obj cube1.off cube1.ply cube1.stl)
  linea_file_size("${WORK_DIR}/${file}" size)
  if(NOT size GREATER 0)
    linea_check_fail("${file}" "missing or empty")
  endif()
endforeach()

linea_check_finish()
