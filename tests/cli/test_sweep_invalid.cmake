# cli.sweep_invalid: a refused feature lists every diagnostic, reports "invalid" and writes no mesh.
include("${CMAKE_CURRENT_LIST_DIR}/cli_check.cmake")
linea_check_fresh_work_dir()
linea_write_grid_obj("${WORK_DIR}/grid.obj" 10 6)
set(tent "-0.3,0,0;-0.15,0,0.4;0.15,0,0.4;0.3,0,0")

# Two faults at once: a negative scale, and a jump from vertex 36 to 38 (no edge).
linea_check(refused EXIT 1 ARGS sweep --input grid.obj --output rib.obj --class rib
  --directrix 35,36,38,39 --section "${tent}" --k=-1 --report rib.json
  STDERR "linea: invalid: k: [^\n]+ \\[negative_scale\\]\n"
         "linea: invalid: directrix\\[[0-9]+\\]: [^\n]+ \\[directrix_not_connected\\]\n"
         "rib\\.obj was not written")
if(EXISTS "${WORK_DIR}/rib.obj")
  linea_check_fail(no_output "rib.obj was written for a refused feature")
endif()

if(NOT EXISTS "${WORK_DIR}/rib.json")
  linea_check_fail(report "rib.json was not written")
  linea_check_finish()
endif()
file(READ "${WORK_DIR}/rib.json" report)
string(JSON status ERROR_VARIABLE json_error GET "${report}" status)
if(json_error OR NOT status STREQUAL "invalid")
  linea_check_fail(status "status '${status}' ${json_error}, expected invalid")
endif()
string(JSON count LENGTH "${report}" diagnostics)
set(codes "")
if(count GREATER 0)
  math(EXPR last "${count} - 1")
  foreach(i RANGE ${last})
    string(JSON code GET "${report}" diagnostics ${i} code)
    string(JSON parameter GET "${report}" diagnostics ${i} parameter)
    string(JSON message GET "${report}" diagnostics ${i} message)
    if(parameter STREQUAL "" OR message STREQUAL "")
      linea_check_fail(diagnostic_${i} "diagnostic ${code} lacks its parameter or message")
    endif()
    list(APPEND codes "${code}")
  endforeach()
endif()
foreach(expected negative_scale directrix_not_connected)
  list(FIND codes "${expected}" position)  # (IN_LIST needs a policy that -P scripts lack)
  if(position EQUAL -1)
    linea_check_fail(code_${expected} "report diagnostics '${codes}' lack ${expected}")
  endif()
endforeach()
string(JSON before GET "${report}" vertices_before)
string(JSON after GET "${report}" vertices_after)
string(JSON added LENGTH "${report}" added_vertices)
if(NOT before EQUAL 77 OR NOT after EQUAL 77 OR NOT added EQUAL 0)
  linea_check_fail(unchanged "${before} -> ${after} vertices, ${added} added; expected no change")
endif()

# An existing output file is left exactly as it was.
file(WRITE "${WORK_DIR}/old.obj" "# not to be overwritten\n")
linea_check(keeps_old EXIT 1 ARGS sweep -i grid.obj -o old.obj --class rib
  --directrix 35,36,37 --section "${tent}" --k0 2 --k1 2
  STDERR "\\[monotone_equal_factors\\]")
file(READ "${WORK_DIR}/old.obj" old)
if(NOT old STREQUAL "# not to be overwritten\n")
  linea_check_fail(old_untouched "old.obj was changed by a refused feature")
endif()

# A section reaching the boundary (rows 0 and 6, three units off row 3) is
# found while building: still a diagnostic.
linea_check(too_wide EXIT 1 ARGS sweep -i grid.obj -o wide.obj --class rib
  --directrix 35,36,37 --section "-3,0,0;0,0,1;3,0,0" STDERR "boundary.*\\[section_wider_than_ring\\]")
# Along the boundary, and a bump on a closed path (round one quad).
linea_check(boundary EXIT 1 ARGS sweep -i grid.obj -o b.obj --class rib
  --directrix 0,1,2 --section "${tent}" STDERR "\\[directrix_on_boundary\\]")
linea_check(closed_bump EXIT 1 ARGS sweep -i grid.obj -o b.obj --class bump --closed
  --directrix 35,36,47,46 --section "${tent}" STDERR "\\[vanishing_needs_open_directrix\\]")
# The input cannot be read: an error, reported as such.
linea_check(missing_input EXIT 1 ARGS sweep -i nothing.obj -o n.obj --class rib
  --directrix 1,2 --section "${tent}" --report missing.json STDERR "nothing\\.obj" ONE_ERROR_LINE)
if(EXISTS "${WORK_DIR}/missing.json")
  file(READ "${WORK_DIR}/missing.json" missing)
  string(JSON status GET "${missing}" status)
  if(NOT status STREQUAL "error")
    linea_check_fail(missing_status "status '${status}', expected error")
  endif()
else()
  linea_check_fail(missing_report "missing.json was not written")
endif()
foreach(file wide.obj b.obj n.obj)
  if(EXISTS "${WORK_DIR}/${file}")
    linea_check_fail("no_${file}" "${file} was written for a refused feature")
  endif()
endforeach()

linea_check_finish()
