# cli.render: `linea render` writes PNG pictures of a mesh file; bad options and files are refused.
include("${CMAKE_CURRENT_LIST_DIR}/cli_check.cmake")
linea_check_fresh_work_dir()
set(cube "${DATA_DIR}/cube.obj")

# The file exists and starts with the 8-byte PNG signature.
function(linea_check_png label file)
  if(NOT EXISTS "${WORK_DIR}/${file}")
    linea_check_fail("${label}_png" "${file} was not written")
    return()
  endif()
  file(READ "${WORK_DIR}/${file}" signature LIMIT 8 HEX)
  if(NOT signature STREQUAL "89504e470d0a1a0a")
    linea_check_fail("${label}_png" "${file} starts with ${signature}, not the PNG signature")
  endif()
  set(LINEA_CHECK_FAILURES "${LINEA_CHECK_FAILURES}" PARENT_SCOPE)
endfunction()

linea_check(plain ARGS render "${cube}" -o plain.png --size 120x90 STDOUT "wrote plain.png")
linea_check_png(plain plain.png)
linea_check(mean ARGS render "${cube}" -o mean.png --map mean --levels 2 --size 120x90
  --wireframe)
linea_check_png(mean mean.png)
linea_check(stripes ARGS render "${cube}" -o stripes.png --map isophote --stripes --size 64x64)
linea_check_png(stripes stripes.png)
linea_check(gaussian ARGS render "${cube}" -o gaussian.png --map Gaussian --range 0.5
  --size 64x48 -l 1)
linea_check_png(gaussian gaussian.png)
linea_check(reflection ARGS render "${cube}" -o reflection.png --map reflection --size 64x48)
linea_check_png(reflection reflection.png)

# Usage errors: exit 2, one error line, no file.
linea_check(bad_map ARGS render "${cube}" -o bad.png --map curl EXIT 2 ONE_ERROR_LINE
  STDERR "curl")
linea_check(bad_size ARGS render "${cube}" -o bad.png --size 0x10 EXIT 2 ONE_ERROR_LINE
  STDERR "0x10")
linea_check(bad_camera ARGS render "${cube}" -o bad.png --camera "1,2,3" EXIT 2 ONE_ERROR_LINE
  STDERR "1,2,3")
linea_check(bad_levels ARGS render "${cube}" -o bad.png --levels -1 EXIT 2 ONE_ERROR_LINE)
linea_check(no_output ARGS render "${cube}" EXIT 2 ONE_ERROR_LINE)
if(EXISTS "${WORK_DIR}/bad.png")
  linea_check_fail(bad_no_file "a refused command wrote bad.png")
endif()

# Runtime errors: exit 1, naming the file.
linea_check(missing_file ARGS render no-such-mesh.obj -o missing.png EXIT 1 ONE_ERROR_LINE
  STDERR "no-such-mesh.obj")
if(EXISTS "${WORK_DIR}/missing.png")
  linea_check_fail(missing_no_file "a failed render wrote missing.png")
endif()
linea_check(too_many_levels ARGS render "${cube}" -o deep.png --levels 11 EXIT 1 ONE_ERROR_LINE
  STDERR "levels")

linea_check_finish()
