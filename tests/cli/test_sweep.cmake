# cli.sweep: a constant rib along an interior row of a flat grid; the report and the OBJ agree.
include("${CMAKE_CURRENT_LIST_DIR}/cli_check.cmake")
linea_check_fresh_work_dir()

# A 10 x 6 grid (11 x 7 vertices); the rib runs along row 3 from column 2 to 8.
linea_write_grid_obj("${WORK_DIR}/grid.obj" 10 6)
set(path "")
foreach(c RANGE 2 8)
  math(EXPR v "3 * 11 + ${c}")
  list(APPEND path ${v})
endforeach()
list(LENGTH path n)
string(REPLACE ";" "," directrix "${path}")
set(tent "-0.3,0,0;-0.15,0,0.4;0.15,0,0.4;0.3,0,0")

linea_check(insert ARGS sweep --input grid.obj --output rib.obj --class rib
  --directrix "${directrix}" --section "${tent}" --refine 0 --report rib.json
  STDOUT "rib: ${n} vertices removed, [0-9]+ added, [0-9]+ influence faces replaced at level 0" "wrote rib\\.obj" "wrote rib\\.json")

if(NOT EXISTS "${WORK_DIR}/rib.json" OR NOT EXISTS "${WORK_DIR}/rib.obj")
  linea_check_fail(files "rib.json or rib.obj was not written")
  linea_check_finish()
endif()
file(READ "${WORK_DIR}/rib.json" report)
string(JSON status ERROR_VARIABLE json_error GET "${report}" status)
if(json_error OR NOT status STREQUAL "ok")
  linea_check_fail(status "status '${status}' ${json_error}, expected ok")
endif()
string(JSON diagnostics LENGTH "${report}" diagnostics)
if(NOT diagnostics EQUAL 0)
  linea_check_fail(diagnostics "${diagnostics} diagnostics on a valid rib")
endif()

# Every directrix vertex is removed and becomes the section's 4 points.
string(JSON removed LENGTH "${report}" removed_vertices)
string(JSON added LENGTH "${report}" added_vertices)
math(EXPR expected_added "4 * ${n}")
if(NOT removed EQUAL n)
  linea_check_fail(removed "${removed} vertices removed, expected ${n}")
endif()
if(NOT added EQUAL expected_added)
  linea_check_fail(added "${added} vertices added, expected ${expected_added}")
endif()
foreach(i RANGE 0 6)
  string(JSON index GET "${report}" removed_vertices ${i})
  list(GET path ${i} expected)
  if(NOT index EQUAL expected)
    linea_check_fail(removed_${i} "removed vertex ${i} is ${index}, expected ${expected}")
  endif()
endforeach()

string(JSON before GET "${report}" vertices_before)
string(JSON after GET "${report}" vertices_after)
math(EXPR expected_after "${before} - ${n} + 4 * ${n}")
if(NOT before EQUAL 77 OR NOT after EQUAL expected_after)
  linea_check_fail(vertex_counts "${before} -> ${after} vertices, expected 77 -> ${expected_after}")
endif()
foreach(key faces_before faces_after influence_faces insert_ms)
  string(JSON value ERROR_VARIABLE json_error GET "${report}" ${key})
  if(json_error OR NOT value GREATER 0)
    linea_check_fail(${key} "'${value}' ${json_error}, expected a number > 0")
  endif()
endforeach()
string(JSON level ERROR_VARIABLE json_error GET "${report}" insertion_level)
if(json_error OR NOT level EQUAL 0)
  linea_check_fail(insertion_level "'${level}' ${json_error}, expected 0 (the control mesh)")
endif()

# The OBJ is the edited control mesh: its vertices are the report's, and the
# section's top (z = 0.4) is among them, since the grid is flat.
linea_obj_vertex_count("${WORK_DIR}/rib.obj" obj_vertices)
if(NOT obj_vertices EQUAL after)
  linea_check_fail(obj_vertices "rib.obj has ${obj_vertices} vertices, the report ${after}")
endif()
file(STRINGS "${WORK_DIR}/rib.obj" vertex_lines REGEX "^v ")
set(top 0)
foreach(line IN LISTS vertex_lines)
  string(REGEX REPLACE "^v +[^ ]+ +[^ ]+ +([^ ]+).*$" "\\1" z "${line}")
  if(z GREATER 0.3999 AND z LESS 0.4001)
    math(EXPR top "${top} + 1")
  endif()
endforeach()
if(top EQUAL 0)
  linea_check_fail(section_height "no vertex of rib.obj has z = 0.4")
endif()

# The result reads back as a valid mesh (still one disk), and refines on request.
linea_check(reread ARGS info rib.obj STDOUT "\n  euler characteristic: +1\n" "\n  boundary loops: +1\n")
linea_check(refined ARGS sweep -i grid.obj -o rib2.obj --class groove --directrix "${directrix}"
  --section "${tent}" --refine 2 --crease 1.5 STDOUT "level 2: " "wrote rib2\\.obj")
linea_check(mixed ARGS sweep -i grid.obj -o mixed.obj --class groove --directrix "${directrix}"
  --section "${tent}" --portion 0:monotone:0.3:1 --portion 3:monotone:1:0.3 STDOUT "wrote mixed\\.obj")
linea_check(cavity ARGS sweep -i grid.obj -o cavity.obj --class cavity --directrix "${directrix}"
  --section "${tent}" --k 0.5 --alpha 0.8 STDOUT "wrote cavity\\.obj")

# A curve near row 3 is snapped onto that row's vertices 2..8.
linea_check(curve ARGS sweep -i grid.obj -o curve.obj --class rib
  --directrix-curve "2.1,3.05,0.1;8,2.95,0.1" --snap-tolerance 0.4 --section "${tent}"
  --report curve.json STDOUT "rib: 7 vertices removed")
file(READ "${WORK_DIR}/curve.json" curve_report)
string(JSON curve_removed GET "${curve_report}" removed_vertices)
string(REGEX REPLACE "[][ \n]" "" curve_removed "${curve_removed}")
if(NOT curve_removed STREQUAL "${directrix}")
  linea_check_fail(curve_path "snapped path ${curve_removed}, expected ${directrix}")
endif()
# A curve far from every edge path is refused, and nothing is written.
linea_check(curve_far EXIT 1 ARGS sweep -i grid.obj -o far.obj --class rib
  --directrix-curve "2,3,4;8,3,4" --snap-tolerance 0.4 --section "${tent}"
  STDERR "directrix_curve")
if(EXISTS "${WORK_DIR}/far.obj")
  linea_check_fail(curve_output "far.obj was written")
endif()
# A curve half-way between rows 2 and 3 follows no edge of the control mesh:
# it goes in one level finer, along level 1's row 5, which the report says.
linea_check(curve_finer ARGS sweep -i grid.obj -o finer.obj --class rib
  --directrix-curve "2,2.5,0;8,2.5,0" --snap-tolerance 0.2 --section "${tent}" --report finer.json
  STDOUT "replaced at level 1 " "wrote finer\\.obj")
file(READ "${WORK_DIR}/finer.json" finer_report)
string(JSON finer_level GET "${finer_report}" insertion_level)
if(NOT finer_level EQUAL 1)
  linea_check_fail(curve_finer_level "insertion_level ${finer_level}, expected 1")
endif()

# A slanted curve from (1, 1) to (7, 3) follows no edge path of the control
# mesh, nor of level 1: the control mesh is cut along it, which the report
# says, and only the path's own vertices (1, 1), (4, 2) and (7, 3) are removed.
linea_check(curve_cut ARGS sweep -i grid.obj -o cut.obj --class rib
  --directrix-curve "1,1,0;7,3,0" --snap-tolerance 0.2 --section "-0.1,0,0;-0.05,0,0.1;0.05,0,0.1;0.1,0,0"
  --report cut.json STDOUT "replaced at level 0 " "directrix: level 0 cut along the curve" "wrote cut\\.obj")
file(READ "${WORK_DIR}/cut.json" cut_report)
string(JSON cut_embedding GET "${cut_report}" directrix_embedding)
string(JSON cut_level GET "${cut_report}" insertion_level)
string(JSON cut_removed GET "${cut_report}" removed_vertices)
string(REGEX REPLACE "[][ \n]" "" cut_removed "${cut_removed}")
if(NOT cut_embedding STREQUAL "cut" OR NOT cut_level EQUAL 0 OR NOT cut_removed STREQUAL "12,26,40")
  linea_check_fail(curve_cut_report "embedding ${cut_embedding} at level ${cut_level}, removed ${cut_removed}; expected cut at level 0, removed 12,26,40")
endif()
string(JSON finer_embedding GET "${finer_report}" directrix_embedding)
if(NOT finer_embedding STREQUAL "refined")
  linea_check_fail(curve_finer_embedding "directrix_embedding ${finer_embedding}, expected refined")
endif()

# A rib 1.6 each side, wider than row 3's 1-ring (a unit each side): it goes
# into the 2-ring. Rows 2 and 4 move out of its way along columns 2 to 8, so
# 7 + 14 vertices go, 7 sections of 4 and the 14 moved come, and the faces
# replaced are the 1-ring's 16 and the 16 beyond them.
linea_check(wide ARGS sweep -i grid.obj -o wide.obj --class rib --directrix "${directrix}"
  --section "-1.6,0,0;-0.8,0,0.6;0.8,0,0.6;1.6,0,0" --report wide.json
  STDOUT "rib: 21 vertices removed, 42 added, 32 influence faces replaced at level 0" "wrote wide\\.obj")
file(READ "${WORK_DIR}/wide.json" wide_report)
string(JSON wide_status GET "${wide_report}" status)
string(JSON wide_faces GET "${wide_report}" influence_faces)
string(JSON wide_after GET "${wide_report}" vertices_after)
string(JSON wide_diagnostics LENGTH "${wide_report}" diagnostics)
if(NOT wide_status STREQUAL "ok" OR NOT wide_faces EQUAL 32 OR NOT wide_after EQUAL 98 OR NOT wide_diagnostics EQUAL 0)
  linea_check_fail(wide_report "status ${wide_status}, ${wide_faces} influence faces, ${wide_after} vertices after, ${wide_diagnostics} diagnostics; expected ok, 32, 98, 0")
endif()

linea_check_finish()
