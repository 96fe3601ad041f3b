# cli.bspline_model: charline --model-out, history, edit, apply on a B-spline model; an edited
# model applies to what fresh charline runs of the edited history give.
include("${CMAKE_CURRENT_LIST_DIR}/cli_check.cmake")
linea_check_fresh_work_dir()

# Runs linea with arguments that may hold ';' (linea_check's ARGS list would split them).
function(linea_run label expected_exit)
  execute_process(COMMAND "${LINEA}" ${ARGN}
    WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err
    TIMEOUT 60)
  if(NOT "${status}" STREQUAL "${expected_exit}")
    linea_check_fail(${label} "exit status ${status}, expected ${expected_exit}: ${out}${err}")
    set(LINEA_CHECK_FAILURES "${LINEA_CHECK_FAILURES}" PARENT_SCOPE)
  else()
    message(STATUS "ok   ${label}")
  endif()
  set(RUN_OUT "${out}" PARENT_SCOPE)
  set(RUN_ERR "${err}" PARENT_SCOPE)
endfunction()

function(expect_same_file label a b)
  file(READ "${WORK_DIR}/${a}" text_a)
  file(READ "${WORK_DIR}/${b}" text_b)
  if(NOT text_a STREQUAL text_b)
    linea_check_fail(${label} "${a} differs from ${b}")
    set(LINEA_CHECK_FAILURES "${LINEA_CHECK_FAILURES}" PARENT_SCOPE)
  endif()
endfunction()

linea_check(make ARGS bspline make --degree 3 --controls 10,10 --extent 1,1 -o plate.bspline
  STDOUT "wrote plate.bspline")

# A circle of radius 0.3 about (0.5, 0.5), the first point repeated; two short lifted lines in it.
set(circle "0.8,0.5,0;0.712,0.712,0;0.5,0.8,0;0.288,0.712,0;0.2,0.5,0;0.288,0.288,0;0.5,0.2,0;0.712,0.288,0;0.8,0.5,0")
set(first "0.4,0.5,0.05;0.6,0.5,0.05")
set(higher "0.4,0.5,0.08;0.6,0.5,0.08")
set(second "0.45,0.45,0.02;0.55,0.45,0.02")
set(cheap --points 4 --limiting-points 12 --adaptive 0 --knots off)
# Escaped, so that each stays one argument through linea_run's argument list.
foreach(line circle first higher second)
  string(REPLACE ";" "\\;" ${line} "${${line}}")
endforeach()

linea_run(charline_model_out 0 charline --input plate.bspline --target "${first}" --limiting "${circle}"
  ${cheap} --output one.bspline --model-out one.json)
if(NOT RUN_OUT MATCHES "wrote one\\.json")
  linea_check_fail(charline_model_out_text "no 'wrote one.json': ${RUN_OUT}")
endif()
linea_run(charline_extends 0 charline --input one.json --target "${second}" --limiting "${circle}"
  ${cheap} --output two.bspline --model-out two.json)

linea_check(history ARGS history two.json
  STDOUT "2 entries; control net 10 x 10"
         "\n0  character line  active  id 1  1 target, 1 limiting line"
         "\n1  character line  active  id 2")

# The model applied gives back the surface `linea charline` wrote.
linea_check(apply ARGS apply two.json -o applied.bspline --obj applied.obj --tessellate 8
  STDOUT "2 of 2 entries applied" "wrote applied\\.bspline" "wrote applied\\.obj")
expect_same_file(apply_equals_charline two.bspline applied.bspline)
linea_check(apply_bad_output ARGS apply two.json -o applied.obj EXIT 1 STDERR "--output")

# Editing the first line equals running the edited history from scratch.
linea_run(edit 0 edit two.json --feature 0 --set "target=${higher}" --set points=5 -o three.json)
if(NOT RUN_OUT MATCHES "feature 0: 2 settings changed")
  linea_check_fail(edit_text "${RUN_OUT}")
endif()
linea_check(apply_edited ARGS apply three.json -o edited.bspline STDOUT "2 of 2 entries applied")
linea_run(fresh_first 0 charline --input plate.bspline --target "${higher}" --limiting "${circle}"
  --points 5 --limiting-points 12 --adaptive 0 --knots off --output fresh1.bspline --model-out fresh1.json)
linea_run(fresh_second 0 charline --input fresh1.json --target "${second}" --limiting "${circle}"
  ${cheap} --output fresh2.bspline --model-out fresh2.json)
expect_same_file(edit_equals_fresh edited.bspline fresh2.bspline)
expect_same_file(edited_model_equals_fresh three.json fresh2.json)

# Suppress, restore, delete.
linea_check(suppress ARGS edit three.json --feature 1 --suppress -o four.json STDOUT "feature 1: suppressed")
linea_check(history_suppressed ARGS history four.json STDOUT "\n1  character line  suppressed  id 2")
linea_check(apply_suppressed ARGS apply four.json -o first_only.bspline STDOUT "1 of 2 entries applied")
expect_same_file(suppressed_equals_first first_only.bspline fresh1.bspline)
linea_check(unsuppress ARGS edit four.json --feature 1 --unsuppress -o five.json STDOUT "feature 1: restored")
expect_same_file(unsuppress_restores five.json three.json)
linea_check(delete ARGS edit three.json --feature 0 --delete -o six.json STDOUT "feature 0: deleted")
linea_check(history_deleted ARGS history six.json STDOUT "1 entry" "\n0  character line  active  id 2")

# Refused edits write nothing.
linea_check(edit_bad_relax ARGS edit two.json --feature 0 --set relax=0.7 -o bad.json EXIT 1
  STDERR "params.relaxation")
linea_run(edit_outside 1 edit two.json --feature 0 --set "target=0.02,0.02,0.05\\;0.05,0.02,0.05" -o bad.json)
if(NOT RUN_ERR MATCHES "feature 0 was not changed")
  linea_check_fail(edit_outside_text "${RUN_ERR}")
endif()
linea_check(edit_sweep_key ARGS edit two.json --feature 0 --set k=2 -o bad.json EXIT 1 STDERR "unknown key 'k'")
linea_check(edit_unknown_key ARGS edit two.json --feature 0 --set foo=2 -o bad.json EXIT 2)
if(EXISTS "${WORK_DIR}/bad.json")
  linea_check_fail(refused_edit_wrote "bad.json was written")
endif()

# The subdivision variant starts a model from a plain mesh: the line is one entry of its history.
linea_write_grid_obj("${WORK_DIR}/grid.obj" 10 10)
linea_run(subdiv_model_out_from_mesh 0 charline --input grid.obj --target "4,5,0.3\\;6,5,0.3"
  --limiting "8,5,0\\;5,8,0\\;2,5,0\\;5,2,0\\;8,5,0" --points 4 --limiting-points 12 --adaptive 0
  --output g.obj --model-out g.json)
linea_check(subdiv_history_from_mesh ARGS history g.json STDOUT "1 entry;" "\n0  character line  active  id 1  [0-9]+ control vertices moved")
linea_check(subdiv_apply_from_mesh ARGS apply g.json -o g_applied.obj STDOUT "wrote g_applied\\.obj")
expect_same_file(subdiv_apply_from_mesh_equals_charline g.obj g_applied.obj)

# On a surface model with a history the character line is appended as one entry.
linea_run(rib 0 sweep --input grid.obj --output rib.obj --class rib --directrix 102,103,104,105
  --section "-0.3,0,0\\;0,0,0.3\\;0.3,0,0" --model-out rib.json)
linea_run(subdiv_model_out 0 charline --input rib.json --target "4,5,0.3\\;6,5,0.3"
  --limiting "8,5,0\\;5,8,0\\;2,5,0\\;5,2,0\\;8,5,0" --points 4 --limiting-points 12 --adaptive 0
  --output moved.obj --model-out moved.json)
linea_check(subdiv_history ARGS history moved.json STDOUT "2 entries;" "\n0  rib  active  id 1" "\n1  character line  active  id 2")
linea_check(subdiv_apply ARGS apply moved.json -o moved_applied.obj STDOUT "wrote moved_applied\\.obj")
expect_same_file(subdiv_apply_equals_charline moved.obj moved_applied.obj)

# Its settings are edited with the `linea charline` keys; the edited model is the one built with them.
linea_run(subdiv_edit 0 edit moved.json --feature 1 --set "target=4,5,0.4\\;6,5,0.4" -o moved2.json)
if(NOT RUN_OUT MATCHES "feature 1: 1 setting changed")
  linea_check_fail(subdiv_edit_text "${RUN_OUT}")
endif()
linea_run(subdiv_model_out_edited 0 charline --input rib.json --target "4,5,0.4\\;6,5,0.4"
  --limiting "8,5,0\\;5,8,0\\;2,5,0\\;5,2,0\\;8,5,0" --points 4 --limiting-points 12 --adaptive 0
  --output moved_fresh.obj --model-out moved_fresh.json)
expect_same_file(subdiv_edited_equals_fresh moved2.json moved_fresh.json)
linea_check(subdiv_apply_edited ARGS apply moved2.json -o moved2.obj STDOUT "wrote moved2\\.obj")
expect_same_file(subdiv_apply_edited_equals_charline moved2.obj moved_fresh.obj)
# An edit of the rib before it solves the line again on the new rib.
linea_check(subdiv_edit_rib ARGS edit moved.json --feature 0 --set k=1.5 -o rib15.json STDOUT "feature 0: 1 setting changed")
linea_check(subdiv_history_rib ARGS history rib15.json STDOUT "\n1  character line  active  id 2")
linea_check(subdiv_edit_sweep_key ARGS edit moved.json --feature 1 --set k=2 -o bad_subdiv.json EXIT 1
  STDERR "unknown key 'k' for a character line")
linea_check(subdiv_edit_sliding ARGS edit moved.json --feature 1 --set sliding=true -o bad_subdiv.json EXIT 1
  STDERR "params.sliding")
linea_run(subdiv_edit_far 1 edit moved.json --feature 1
  --set "limiting=8,5,3\\;5,8,3\\;2,5,3\\;5,2,3\\;8,5,3" -o bad_subdiv.json)
if(NOT RUN_ERR MATCHES "params.limiting: point 0" OR NOT RUN_ERR MATCHES "feature 1 was not changed")
  linea_check_fail(subdiv_edit_far_text "${RUN_ERR}")
endif()
if(EXISTS "${WORK_DIR}/bad_subdiv.json")
  linea_check_fail(subdiv_refused_edit_wrote "bad_subdiv.json was written")
endif()

linea_check_finish()
