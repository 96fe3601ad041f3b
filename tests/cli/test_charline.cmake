# cli.charline: `linea bspline make` writes a patch, `linea charline` deforms it and reports;
# bad invocations exit non-zero and write no surface.
include("${CMAKE_CURRENT_LIST_DIR}/cli_check.cmake")
linea_check_fresh_work_dir()

linea_check(make ARGS bspline make --degree 3 --controls 12,12 --extent 10,10 -o flat.bspline
  STDOUT "wrote flat.bspline")
if(NOT EXISTS "${WORK_DIR}/flat.bspline")
  linea_check_fail(make_file "flat.bspline was not written")
endif()
linea_check(make_bent ARGS bspline make --degree 2 --controls 6,5 --extent 2,3 --bend 2
  -o bent.bspline STDOUT "wrote bent.bspline")

# A closed circle of radius 3.5 about (5, 5), the first point repeated at the end.
set(circle "8.5,5,0;8.031,6.75,0;6.75,8.031,0;5,8.5,0;3.25,8.031,0;1.969,6.75,0;1.5,5,0;1.969,3.25,0;3.25,1.969,0;5,1.5,0;6.75,1.969,0;8.031,3.25,0;8.5,5,0")
set(target_line "4,5,0.3;5,5,0.3;6,5,0.3")

# Quoted arguments keep their ';' (linea_check's ARGS list would split them).
execute_process(COMMAND "${LINEA}" charline --input flat.bspline --target "${target_line}"
                        --limiting "${circle}" --points 5 --law arclength --tangency none
                        --output out.bspline --obj out.obj --tessellate 8 --iges out.igs
                        --report report.json
  WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err
  TIMEOUT 60)
if(NOT status EQUAL 0)
  linea_check_fail(charline "exit status ${status}: ${err}")
else()
  message(STATUS "ok   charline")
endif()
foreach(file out.bspline out.obj out.igs report.json)
  if(NOT EXISTS "${WORK_DIR}/${file}")
    linea_check_fail(charline_${file} "${file} was not written")
  endif()
endforeach()
if(EXISTS "${WORK_DIR}/report.json")
  file(READ "${WORK_DIR}/report.json" json)
  string(JSON report_status ERROR_VARIABLE json_error GET "${json}" status)
  if(NOT report_status STREQUAL "ok")
    linea_check_fail(report_status "status is '${report_status}' ${json_error}")
  endif()
  foreach(key diagnostics lines iterations knots_added free_nodes gaussian_curvature_range
              solve_ms)
    string(JSON value ERROR_VARIABLE json_error GET "${json}" ${key})
    if(json_error)
      linea_check_fail(report_${key} "report.json has no '${key}'")
    endif()
  endforeach()
  string(JSON kind ERROR_VARIABLE json_error GET "${json}" lines 0 kind)
  if(NOT kind STREQUAL "target")
    linea_check_fail(report_kind "lines[0].kind is '${kind}', not 'target'")
  endif()
  string(JSON deviation ERROR_VARIABLE json_error GET "${json}" lines 0 max_relative_deviation)
  string(JSON constraints ERROR_VARIABLE json_error GET "${json}" lines 1 constraints)
  if(json_error OR constraints LESS 1)
    linea_check_fail(report_constraints "lines[1].constraints is '${constraints}'")
  endif()
  string(JSON range_length ERROR_VARIABLE json_error LENGTH "${json}" gaussian_curvature_range)
  if(NOT range_length EQUAL 2)
    linea_check_fail(report_range "gaussian_curvature_range has ${range_length} entries")
  endif()
endif()

# A limiting line that is not closed: refused by the library, exit 1, no surface written.
execute_process(COMMAND "${LINEA}" charline --input flat.bspline --target "${target_line}"
                        --limiting "2,2,0;8,2,0;8,8,0;2,8,0" --output open.bspline --obj open.obj
  WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err
  TIMEOUT 60)
if(status EQUAL 0 OR NOT err MATCHES "linea: error: .*closed")
  linea_check_fail(open_limiting "exit status ${status}, stderr: ${err}")
else()
  message(STATUS "ok   open_limiting")
endif()
foreach(file open.bspline open.obj)
  if(EXISTS "${WORK_DIR}/${file}")
    linea_check_fail(open_limiting_${file} "a refused command wrote ${file}")
  endif()
endforeach()

# Usage errors: exit 2, one error line, nothing written.
linea_check(bad_target ARGS charline --input flat.bspline --target 4,5 --limiting 1,1,1
  --output bad.bspline EXIT 2 ONE_ERROR_LINE STDERR "4,5")
linea_check(bad_law ARGS charline --input flat.bspline --target 4,5,0 --limiting 1,1,1
  --law spiral --output bad.bspline EXIT 2 ONE_ERROR_LINE STDERR "spiral")
linea_check(no_output ARGS charline --input flat.bspline --target 4,5,0 --limiting 1,1,1
  EXIT 2 ONE_ERROR_LINE)
linea_check(bad_degree ARGS bspline make --degree 0 --controls 4,4 -o bad.bspline EXIT 2
  ONE_ERROR_LINE)
linea_check(bad_controls ARGS bspline make --controls 4 -o bad.bspline EXIT 2 ONE_ERROR_LINE
  STDERR "4")
linea_check(missing_input ARGS charline --input no-such.bspline --target 4,5,0
  --limiting 1,1,1 --output bad.bspline EXIT 1 ONE_ERROR_LINE STDERR "no-such.bspline")
if(EXISTS "${WORK_DIR}/bad.bspline")
  linea_check_fail(bad_no_file "a refused command wrote bad.bspline")
endif()

linea_check_finish()
