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

# Several target lines at once, the first with an initial line: the report lists each target,
# then the limiting line.
set(second_line "4,6.5,-0.2;5,6.5,-0.2;6,6.5,-0.2")
execute_process(COMMAND "${LINEA}" charline --input flat.bspline --target "${target_line}"
                        --initial "4,5,0;6,5,0" --target "${second_line}" --limiting "${circle}"
                        --points 5 --output two.bspline --report two.json
  WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err
  TIMEOUT 60)
if(NOT status EQUAL 0)
  linea_check_fail(two_targets "exit status ${status}: ${err}")
elseif(EXISTS "${WORK_DIR}/two.json")
  file(READ "${WORK_DIR}/two.json" json)
  string(JSON count ERROR_VARIABLE json_error LENGTH "${json}" lines)
  string(JSON kind0 ERROR_VARIABLE json_error GET "${json}" lines 0 kind)
  string(JSON kind1 ERROR_VARIABLE json_error GET "${json}" lines 1 kind)
  string(JSON kind2 ERROR_VARIABLE json_error GET "${json}" lines 2 kind)
  string(JSON constraints1 ERROR_VARIABLE json_error GET "${json}" lines 1 constraints)
  string(JSON deviation1 ERROR_VARIABLE json_error GET "${json}" lines 1 max_relative_deviation)
  if(NOT count EQUAL 3 OR NOT kind0 STREQUAL "target" OR NOT kind1 STREQUAL "target"
     OR NOT kind2 STREQUAL "limiting" OR constraints1 LESS 5 OR deviation1 GREATER 0.01)
    linea_check_fail(two_targets_report
      "lines: ${count} (${kind0}, ${kind1}, ${kind2}), lines[1]: ${constraints1} constraints, deviation ${deviation1}")
  else()
    message(STATUS "ok   two_targets")
  endif()
else()
  linea_check_fail(two_targets "two.json was not written")
endif()

# Two limiting lines: a circle inside the first cuts a hole, the area is the annulus between.
# The report lists the target, then each limiting line.
set(inner_circle "6.2,5,0;6.039,5.6,0;5.6,6.039,0;5,6.2,0;4.4,6.039,0;3.961,5.6,0;3.8,5,0;3.961,4.4,0;4.4,3.961,0;5,3.8,0;5.6,3.961,0;6.039,4.4,0;6.2,5,0")
execute_process(COMMAND "${LINEA}" charline --input flat.bspline --target "7.2,4,0.2;7.3,5,0.2;7.2,6,0.2"
                        --limiting "${circle}" --limiting "${inner_circle}" --limiting-points 24
                        --points 5 --output annulus.bspline --report annulus.json
  WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err
  TIMEOUT 60)
if(NOT status EQUAL 0 OR NOT EXISTS "${WORK_DIR}/annulus.json")
  linea_check_fail(two_limiting "exit status ${status}: ${err}")
else()
  file(READ "${WORK_DIR}/annulus.json" json)
  string(JSON count ERROR_VARIABLE json_error LENGTH "${json}" lines)
  string(JSON kind0 ERROR_VARIABLE json_error GET "${json}" lines 0 kind)
  string(JSON kind1 ERROR_VARIABLE json_error GET "${json}" lines 1 kind)
  string(JSON kind2 ERROR_VARIABLE json_error GET "${json}" lines 2 kind)
  string(JSON constraints2 ERROR_VARIABLE json_error GET "${json}" lines 2 constraints)
  string(JSON deviation0 ERROR_VARIABLE json_error GET "${json}" lines 0 max_relative_deviation)
  string(JSON deviation2 ERROR_VARIABLE json_error GET "${json}" lines 2 max_relative_deviation)
  if(NOT count EQUAL 3 OR NOT kind0 STREQUAL "target" OR NOT kind1 STREQUAL "limiting"
     OR NOT kind2 STREQUAL "limiting" OR constraints2 LESS 24 OR deviation0 GREATER 0.001
     OR deviation2 GREATER 0.001)
    linea_check_fail(two_limiting_report
      "lines: ${count} (${kind0}, ${kind1}, ${kind2}), lines[2]: ${constraints2} constraints, deviations ${deviation0}, ${deviation2}")
  else()
    message(STATUS "ok   two_limiting")
  endif()
endif()

# A target crossing the hole lies outside the area: refused, nothing written.
execute_process(COMMAND "${LINEA}" charline --input flat.bspline --target "${target_line}"
                        --limiting "${circle}" --limiting "${inner_circle}" --output hole.bspline
  WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err
  TIMEOUT 60)
if(status EQUAL 0 OR NOT err MATCHES "params.target: .*outside the limiting lines' area")
  linea_check_fail(target_in_hole "exit status ${status}, stderr: ${err}")
elseif(EXISTS "${WORK_DIR}/hole.bspline")
  linea_check_fail(target_in_hole_file "a refused command wrote hole.bspline")
else()
  message(STATUS "ok   target_in_hole")
endif()

# Sliding points with a turning tangent plane.
execute_process(COMMAND "${LINEA}" charline --input flat.bspline --target "${target_line}"
                        --initial "4,4.8,0;6,4.8,0" --sliding --tangency target --twist 0,10
                        --limiting "${circle}" --points 5 --output slide.bspline --report slide.json
  WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err
  TIMEOUT 60)
if(NOT status EQUAL 0 OR NOT EXISTS "${WORK_DIR}/slide.json")
  linea_check_fail(sliding_twist "exit status ${status}: ${err}")
else()
  file(READ "${WORK_DIR}/slide.json" json)
  string(JSON report_status ERROR_VARIABLE json_error GET "${json}" status)
  string(JSON constraints ERROR_VARIABLE json_error GET "${json}" lines 0 constraints)
  # Tangency at every point: each brings a position and a tangency constraint.
  if(NOT report_status STREQUAL "ok" OR constraints LESS 10)
    linea_check_fail(sliding_twist_report "status ${report_status}, ${constraints} constraints")
  else()
    message(STATUS "ok   sliding_twist")
  endif()
endif()

# The point count from an accuracy: a smaller accuracy gives a curved target more points.
set(arc_line "3.5,5,0.3;4,5.4,0.3;4.5,5.6,0.3;5,5.7,0.3;5.5,5.6,0.3;6,5.4,0.3;6.5,5,0.3")
set(accuracy_counts "")
foreach(accuracy 0.01 0.001)
  execute_process(COMMAND "${LINEA}" charline --input flat.bspline --target "${arc_line}"
                          --limiting "${circle}" --accuracy ${accuracy} --adaptive 0
                          --output accuracy.bspline --report accuracy.json
    WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err
    TIMEOUT 60)
  if(NOT status EQUAL 0 OR NOT EXISTS "${WORK_DIR}/accuracy.json")
    linea_check_fail(accuracy_${accuracy} "exit status ${status}: ${err}")
  else()
    file(READ "${WORK_DIR}/accuracy.json" json)
    string(JSON constraints ERROR_VARIABLE json_error GET "${json}" lines 0 constraints)
    list(APPEND accuracy_counts ${constraints})
  endif()
endforeach()
list(LENGTH accuracy_counts count)
if(count EQUAL 2)
  list(GET accuracy_counts 0 coarse)
  list(GET accuracy_counts 1 fine)
  if(coarse LESS 3 OR NOT fine GREATER coarse)
    linea_check_fail(accuracy_counts "accuracy 0.01: ${coarse} points, 0.001: ${fine} points")
  else()
    message(STATUS "ok   accuracy_counts (${coarse} < ${fine})")
  endif()
endif()

# An initial line the library refuses is named by its host field; nothing is written.
execute_process(COMMAND "${LINEA}" charline --input flat.bspline --target "${target_line}"
                        --target "${target_line}" --initial "4,5,0;6,5,0" --initial "1,1,0"
                        --limiting "${circle}" --output refused.bspline
  WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err
  TIMEOUT 60)
if(status EQUAL 0 OR NOT err MATCHES "params.extra_targets\\[0\\].initial_count")
  linea_check_fail(short_initial "exit status ${status}, stderr: ${err}")
else()
  message(STATUS "ok   short_initial")
endif()
if(EXISTS "${WORK_DIR}/refused.bspline")
  linea_check_fail(short_initial_file "a refused command wrote refused.bspline")
endif()

# Usage errors of the line options: exit 2, one error line, nothing written.
linea_check(points_and_accuracy ARGS charline --input flat.bspline --target 4,5,0 --limiting 1,1,1
  --points 5 --accuracy 0.001 --output bad.bspline EXIT 2 ONE_ERROR_LINE STDERR "accuracy")
linea_check(negative_accuracy ARGS charline --input flat.bspline --target 4,5,0 --limiting 1,1,1
  --accuracy -1 --output bad.bspline EXIT 2 ONE_ERROR_LINE STDERR "accuracy")
linea_check(twist_without_tangency ARGS charline --input flat.bspline --target 4,5,0
  --limiting 1,1,1 --twist 0,10 --output bad.bspline EXIT 2 ONE_ERROR_LINE STDERR "--twist")
linea_check(twist_too_large ARGS charline --input flat.bspline --target 4,5,0 --limiting 1,1,1
  --tangency target --twist 0,95 --output bad.bspline EXIT 2 ONE_ERROR_LINE STDERR "0,95")
linea_check(twist_not_a_pair ARGS charline --input flat.bspline --target 4,5,0 --limiting 1,1,1
  --tangency target --twist 10 --output bad.bspline EXIT 2 ONE_ERROR_LINE STDERR "A0,A1")
linea_check(more_initials ARGS charline --input flat.bspline --target 4,5,0 --initial 1,1,0
  --initial 2,2,0 --limiting 1,1,1 --output bad.bspline EXIT 2 ONE_ERROR_LINE STDERR "--initial")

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
