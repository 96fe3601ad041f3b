# cli.errors: bad input gives one "linea: error:" line naming the culprit and exit 1 (runtime) or 2 (usage).
include("${CMAKE_CURRENT_LIST_DIR}/cli_check.cmake")
linea_check_fresh_work_dir()
set(cube "${DATA_DIR}/cube.obj")
file(COPY "${cube}" DESTINATION "${WORK_DIR}")
file(RENAME "${WORK_DIR}/cube.obj" "${WORK_DIR}/cube.xyz")
file(WRITE "${WORK_DIR}/broken.obj" "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 7\n")

# Runtime errors: exit 1, the library's message.
linea_check(missing_file EXIT 1 ARGS info no_such_mesh.obj
  STDERR "no_such_mesh\\.obj" ONE_ERROR_LINE)
linea_check(missing_file_refine EXIT 1 ARGS refine no_such_mesh.obj -o out.obj -l 1
  STDERR "no_such_mesh\\.obj" ONE_ERROR_LINE)
linea_check(unknown_input_extension EXIT 1 ARGS info cube.xyz
  STDERR "\\.xyz" ONE_ERROR_LINE)
linea_check(unknown_output_extension EXIT 1 ARGS refine "${cube}" -o out.xyz -l 1
  STDERR "out\\.xyz" ONE_ERROR_LINE)
linea_check(malformed_file EXIT 1 ARGS info broken.obj STDERR "broken\\.obj" ONE_ERROR_LINE)
linea_check(level_too_high EXIT 1 ARGS refine "${cube}" -o out.obj --levels 11
  STDERR "11" ONE_ERROR_LINE)
linea_check(unwritable_output EXIT 1 ARGS refine "${cube}" -o no_such_dir/out.obj -l 1
  STDERR "no_such_dir/out\\.obj" ONE_ERROR_LINE)

# Usage errors: exit 2, before any work.
linea_check(negative_levels EXIT 2 ARGS refine "${cube}" -o out.obj --levels -1
  STDERR "--levels" "-1" ONE_ERROR_LINE)
linea_check(non_numeric_levels EXIT 2 ARGS refine "${cube}" -o out.obj --levels two
  STDERR "--levels" ONE_ERROR_LINE)
linea_check(missing_output EXIT 2 ARGS refine "${cube}" --levels 1
  STDERR "--output" ONE_ERROR_LINE)
linea_check(unknown_scheme EXIT 2 ARGS refine "${cube}" -o out.obj -l 1 --scheme doo-sabin
  STDERR "doo-sabin" ONE_ERROR_LINE)
linea_check(unknown_subcommand EXIT 2 ARGS frobnicate STDERR "frobnicate" ONE_ERROR_LINE)
linea_check(unknown_option EXIT 2 ARGS --frobnicate STDERR "--frobnicate" ONE_ERROR_LINE)
linea_check(no_command EXIT 2 ARGS STDERR "command" ONE_ERROR_LINE)
linea_check(missing_info_file EXIT 2 ARGS info STDERR "FILE" ONE_ERROR_LINE)

if(EXISTS "${WORK_DIR}/out.obj")
  linea_check_fail(nothing_written "a failed run left out.obj behind")
endif()

# Help and version succeed on every command.
linea_check(help ARGS --help STDOUT "info" "refine" "sweep" "demo")
foreach(command info refine sweep demo)
  linea_check("${command}_help" ARGS ${command} --help STDOUT "Usage: linea ${command}")
endforeach()
linea_check(version ARGS --version STDOUT "^[0-9]+\\.[0-9]+\\.[0-9]+")

linea_check_finish()
