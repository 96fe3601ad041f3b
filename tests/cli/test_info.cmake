# cli.info: `linea info` on the crease-tagged cube, as text and as JSON.
include("${CMAKE_CURRENT_LIST_DIR}/cli_check.cmake")
linea_check_fresh_work_dir()
set(cube "${DATA_DIR}/cube.obj")

# Each label starts a line ("\n  "), so "vertices" cannot match "corner vertices".
linea_check(text ARGS info "${cube}"
  STDOUT "\n  vertices: +8\n" "\n  faces: +6\n" "\n  edges: +12\n"
         "\n  euler characteristic: +2\n" "\n  genus: +0\n" "\n  components: +1\n"
         "\n  boundary edges: +0\n" "\n  boundary loops: +0\n" "\n  crease edges: +2\n"
         "\n  corner vertices: +1\n" "\n  non-quad faces: +0\n")

linea_check(json ARGS info "${cube}" --json)
set(json "${LINEA_CHECK_STDOUT}")
foreach(pair vertex_count=8 face_count=6 edge_count=12 euler_characteristic=2 genus=0
             boundary_loop_count=0 crease_edge_count=2 corner_vertex_count=1)
  string(REPLACE "=" ";" pair "${pair}")
  list(GET pair 0 key)
  list(GET pair 1 expected)
  string(JSON value ERROR_VARIABLE json_error GET "${json}" ${key})
  if(json_error OR NOT "${value}" STREQUAL "${expected}")
    linea_check_fail("json ${key}" "got '${value}' ${json_error}, expected ${expected}")
  endif()
endforeach()
string(JSON scheme ERROR_VARIABLE json_error GET "${json}" scheme)
if(NOT scheme STREQUAL "catmark")
  linea_check_fail("json scheme" "got '${scheme}', expected catmark")
endif()

linea_check_finish()
