# Helpers for the CLI test scripts: run `linea` once and check its exit status and output.
#
# linea_check(<label> ARGS <arg>... [EXIT <code>] [STDOUT <regex>...] [STDERR <regex>...]
#             [ONE_ERROR_LINE])
#   Runs ${LINEA} with ARGS in ${WORK_DIR}. EXIT defaults to 0. Every STDOUT / STDERR
#   regex must match (CMake regexes: use \n, not ^, to anchor at a line start).
#   ONE_ERROR_LINE requires stderr to be exactly one "linea: error: ..." line.
#   Failures are collected in LINEA_CHECK_FAILURES (parent scope); call
#   linea_check_finish() at the end of the script.

function(linea_check label)
  cmake_parse_arguments(PARSE_ARGV 1 CHECK "ONE_ERROR_LINE" "EXIT" "ARGS;STDOUT;STDERR")
  if(NOT DEFINED CHECK_EXIT)
    set(CHECK_EXIT 0)
  endif()
  execute_process(COMMAND "${LINEA}" ${CHECK_ARGS}
    WORKING_DIRECTORY "${WORK_DIR}"
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err
    TIMEOUT 60)
  set(problems "")
  if(NOT "${status}" STREQUAL "${CHECK_EXIT}")
    string(APPEND problems "\n  exit status ${status}, expected ${CHECK_EXIT}")
  endif()
  foreach(regex IN LISTS CHECK_STDOUT)
    if(NOT out MATCHES "${regex}")
      string(APPEND problems "\n  stdout does not match '${regex}'")
    endif()
  endforeach()
  foreach(regex IN LISTS CHECK_STDERR)
    if(NOT err MATCHES "${regex}")
      string(APPEND problems "\n  stderr does not match '${regex}'")
    endif()
  endforeach()
  if(CHECK_ONE_ERROR_LINE AND NOT err MATCHES "^linea: error: [^\n]+\n$")
    string(APPEND problems "\n  stderr is not exactly one 'linea: error: ...' line")
  endif()
  if(problems)
    string(REPLACE ";" " " shown_args "${CHECK_ARGS}")
    message(STATUS "FAIL ${label}: linea ${shown_args}${problems}\n"
                   "--- stdout ---\n${out}--- stderr ---\n${err}--------------")
    set(LINEA_CHECK_FAILURES "${LINEA_CHECK_FAILURES};${label}" PARENT_SCOPE)
  else()
    message(STATUS "ok   ${label}")
  endif()
  set(LINEA_CHECK_STDOUT "${out}" PARENT_SCOPE)
endfunction()

# Records a failure found by the script itself (not by linea_check).
function(linea_check_fail label why)
  message(STATUS "FAIL ${label}: ${why}")
  set(LINEA_CHECK_FAILURES "${LINEA_CHECK_FAILURES};${label}" PARENT_SCOPE)
endfunction()

# Gives a fresh, empty ${WORK_DIR}.
macro(linea_check_fresh_work_dir)
  if(NOT LINEA OR NOT WORK_DIR)
    message(FATAL_ERROR "run with -DLINEA=<linea executable> -DWORK_DIR=<scratch dir>")
  endif()
  file(REMOVE_RECURSE "${WORK_DIR}")
  file(MAKE_DIRECTORY "${WORK_DIR}")
endmacro()

# Fails the script (so ctest fails the test) if any check failed.
macro(linea_check_finish)
  if(LINEA_CHECK_FAILURES)
    string(REPLACE ";" " " _linea_failed "${LINEA_CHECK_FAILURES}")
    message(FATAL_ERROR "failed checks:${_linea_failed}")
  endif()
endmacro()

# Sets <out_var> to the number of face lines in an OBJ file.
function(linea_obj_face_count file out_var)
  file(STRINGS "${file}" faces REGEX "^f ")
  list(LENGTH faces count)
  set(${out_var} ${count} PARENT_SCOPE)
endfunction()

# Sets <out_var> to the size of a file in bytes, 0 when it does not exist.
function(linea_file_size file out_var)
  set(size 0)
  if(EXISTS "${file}")
    file(SIZE "${file}" size)
  endif()
  set(${out_var} ${size} PARENT_SCOPE)
endfunction()

# Sets <out_var> to the number of vertex lines in an OBJ file.
function(linea_obj_vertex_count file out_var)
  file(STRINGS "${file}" vertices REGEX "^v ")
  list(LENGTH vertices count)
  set(${out_var} ${count} PARENT_SCOPE)
endfunction()

# Writes a flat grid of <columns> x <rows> unit quads in the plane z = 0 as an OBJ.
# Vertex (column c, row r) has 0-based index r * (columns + 1) + c and sits at (c, r, 0);
# faces are counter-clockwise seen from +z (normals point up).
function(linea_write_grid_obj file columns rows)
  set(text "# ${columns} x ${rows} quad grid written by the CLI tests\n")
  foreach(r RANGE ${rows})
    foreach(c RANGE ${columns})
      string(APPEND text "v ${c} ${r} 0\n")
    endforeach()
  endforeach()
  math(EXPR last_row "${rows} - 1")
  math(EXPR last_column "${columns} - 1")
  math(EXPR stride "${columns} + 1")
  foreach(r RANGE ${last_row})
    foreach(c RANGE ${last_column})
      math(EXPR a "${r} * ${stride} + ${c} + 1")  # OBJ indices are 1-based
      math(EXPR b "${a} + 1")
      math(EXPR d "${a} + ${stride}")
      math(EXPR e "${d} + 1")
      string(APPEND text "f ${a} ${b} ${e} ${d}\n")
    endforeach()
  endforeach()
  file(WRITE "${file}" "${text}")
endfunction()
