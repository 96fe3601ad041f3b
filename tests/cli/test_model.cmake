# cli.model: sweep --model-out, history, edit, apply; an edited model applies to what a fresh sweep gives.
include("${CMAKE_CURRENT_LIST_DIR}/cli_check.cmake")
linea_check_fresh_work_dir()

# A 10 x 6 grid (11 x 7 vertices): a rib along row 3, then a groove along row 1.
linea_write_grid_obj("${WORK_DIR}/grid.obj" 10 6)
set(tent "-0.3,0,0;-0.15,0,0.4;0.15,0,0.4;0.3,0,0")

linea_check(rib ARGS sweep --input grid.obj --output rib.obj --class rib --directrix 35,36,37,38,39
  --section "${tent}" --model-out one.json
  STDOUT "wrote one\\.json")
linea_check(groove ARGS sweep --input one.json --output two.obj --class groove --directrix 13,14,15,16
  --section "${tent}" --k 0.5 --model-out two.json
  STDOUT "one\\.json: 92 vertices" "wrote two\\.json")
linea_check(history ARGS history two.json
  STDOUT "2 entries" "\n0  rib  active  id 1  directrix of 5 vertices from 35"
         "\n1  groove  active  id 2  directrix of 4 vertices from 13")

# The model applied gives back the mesh `linea sweep` wrote.
linea_check(apply ARGS apply two.json -o applied.obj STDOUT "2 of 2 entries applied" "wrote applied\\.obj")
file(READ "${WORK_DIR}/two.obj" direct)
file(READ "${WORK_DIR}/applied.obj" applied)
if(NOT direct STREQUAL applied)
  linea_check_fail(apply_equals_sweep "applied.obj differs from two.obj")
endif()

# Editing the rib's scale and start equals sweeping the edited history from scratch.
linea_check(edit ARGS edit two.json --feature 0 --set k=1.5 --set directrix=34,35,36,37 -o three.json
  STDOUT "feature 0: 2 settings changed" "wrote three\\.json")
linea_check(apply_edited ARGS apply three.json -o edited.obj)
linea_check(scratch_rib ARGS sweep --input grid.obj --output s1.obj --class rib --directrix 34,35,36,37
  --section "${tent}" --k 1.5 --model-out s1.json)
linea_check(scratch_groove ARGS sweep --input s1.json --output scratch.obj --class groove
  --directrix 13,14,15,16 --section "${tent}" --k 0.5)
file(READ "${WORK_DIR}/edited.obj" edited)
file(READ "${WORK_DIR}/scratch.obj" scratch)
if(NOT edited STREQUAL scratch)
  linea_check_fail(edit_equals_scratch "edited.obj differs from scratch.obj")
endif()

# Suppressing the groove leaves the rib alone; --unsuppress brings it back; --delete removes it.
linea_check(suppress ARGS edit two.json --feature 1 --suppress -o four.json STDOUT "feature 1: suppressed")
linea_check(history_suppressed ARGS history four.json STDOUT "\n1  groove  suppressed  id 2")
linea_check(apply_suppressed ARGS apply four.json -o suppressed.obj STDOUT "1 of 2 entries applied")
file(READ "${WORK_DIR}/rib.obj" rib)
file(READ "${WORK_DIR}/suppressed.obj" suppressed)
if(NOT rib STREQUAL suppressed)
  linea_check_fail(suppress_equals_rib "suppressed.obj differs from rib.obj")
endif()
linea_check(unsuppress ARGS edit four.json --feature 1 --unsuppress -o five.json)
linea_check(apply_unsuppressed ARGS apply five.json -o restored.obj)
file(READ "${WORK_DIR}/restored.obj" restored)
if(NOT restored STREQUAL direct)
  linea_check_fail(unsuppress_restores "restored.obj differs from two.obj")
endif()
linea_check(delete ARGS edit two.json --feature 0 --delete -o six.json STDOUT "feature 0: deleted")
linea_check(history_deleted ARGS history six.json STDOUT "1 entry" "\n0  groove  active  id 2")
linea_check(refine ARGS apply two.json -o refined.obj --refine 1 STDOUT "level 1: ")

# Refusals: a check that fails (exit 1, nothing written), a feature that does not exist, usage errors (exit 2).
linea_check(refused ARGS edit two.json --feature 0 --set k=-1 -o bad.json EXIT 1
  STDERR "negative_scale" "bad\\.json was not written")
if(EXISTS "${WORK_DIR}/bad.json")
  linea_check_fail(refused_written "bad.json was written although the edit was refused")
endif()
linea_check(no_feature ARGS edit two.json --feature 9 --delete -o bad.json EXIT 1 ONE_ERROR_LINE
  STDERR "index: 9 is past the 2 entries")
linea_check(unknown_key ARGS edit two.json --feature 0 --set height=3 -o bad.json EXIT 2 ONE_ERROR_LINE
  STDERR "unknown key 'height'")
linea_check(nothing_to_do ARGS edit two.json --feature 0 -o bad.json EXIT 2 ONE_ERROR_LINE)
linea_check(not_a_model ARGS edit two.json --feature 0 --delete -o bad.obj EXIT 2 ONE_ERROR_LINE
  STDERR "\\.json")
file(WRITE "${WORK_DIR}/corrupt.json" "{\"format\": \"linea-model\", \"version\": 1}")
linea_check(corrupt ARGS history corrupt.json EXIT 1 ONE_ERROR_LINE STDERR "options: missing")
file(WRITE "${WORK_DIR}/future.json" "{\"format\": \"linea-model\", \"version\": 7}")
linea_check(future ARGS apply future.json -o x.obj EXIT 1 ONE_ERROR_LINE STDERR "version: 7 is not supported")

linea_check_finish()
