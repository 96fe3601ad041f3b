# cli.render_analysis: `linea render` draws B-spline files, highlight and silhouette maps,
# deviation maps against a reference and light lines; bad combinations are refused.
include("${CMAKE_CURRENT_LIST_DIR}/cli_check.cmake")
linea_check_fresh_work_dir()
set(cube "${DATA_DIR}/cube.obj")
set(cylinder "${DATA_DIR}/quarter_cylinder.bspline")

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

# B-spline files: exact curvature maps, light lines, the control net.
linea_check(bspline_mean ARGS render "${cylinder}" -o bspline_mean.png --map mean --size 96x72
  --samples 16 STDOUT "wrote bspline_mean.png")
linea_check_png(bspline_mean bspline_mean.png)
linea_check(bspline_lines ARGS render "${cylinder}" -o bspline_lines.png --map isophote --lines 5
  --wireframe --size 96x72)
linea_check_png(bspline_lines bspline_lines.png)
linea_check(bspline_silhouette ARGS render "${cylinder}" -o bspline_silhouette.png
  --map silhouette --lines 1 --size 64x48)
linea_check_png(bspline_silhouette bspline_silhouette.png)

# Meshes: highlight lines, silhouettes, deviation of a surface to itself.
linea_check(highlight ARGS render "${cube}" -o highlight.png --map highlight --lines 3
  --size 64x48 -l 2)
linea_check_png(highlight highlight.png)
linea_check(highlight_light ARGS render "${cylinder}" -o highlight_light.png --map highlight
  --light 0,0,1 --light-point 3,1,0 --lines 2 --size 64x48)
linea_check_png(highlight_light highlight_light.png)
linea_check(silhouette ARGS render "${cube}" -o silhouette.png --map silhouette --size 64x48)
linea_check_png(silhouette silhouette.png)
linea_check(deviation ARGS render "${cube}" -o deviation.png --map deviation --reference "${cube}"
  --size 64x48 -l 1)
linea_check_png(deviation deviation.png)

# The same picture twice gives the same bytes.
linea_check(again ARGS render "${cylinder}" -o bspline_lines2.png --map isophote --lines 5
  --wireframe --size 96x72)
file(SHA256 "${WORK_DIR}/bspline_lines.png" first)
file(SHA256 "${WORK_DIR}/bspline_lines2.png" second)
if(NOT first STREQUAL second)
  linea_check_fail(deterministic "two renders of the same B-spline picture differ")
endif()

# Usage errors: exit 2, one error line, no file.
linea_check(deviation_without_reference ARGS render "${cube}" -o bad.png --map deviation
  EXIT 2 ONE_ERROR_LINE STDERR "--reference")
linea_check(reference_without_deviation ARGS render "${cube}" -o bad.png --map mean
  --reference "${cube}" EXIT 2 ONE_ERROR_LINE STDERR "--reference")
linea_check(bad_lines ARGS render "${cube}" -o bad.png --map mean --lines 65 EXIT 2
  ONE_ERROR_LINE STDERR "65")
linea_check(bad_light ARGS render "${cube}" -o bad.png --map isophote --light 1,2 EXIT 2
  ONE_ERROR_LINE STDERR "1,2")
linea_check(zero_light ARGS render "${cube}" -o bad.png --map isophote --light 0,0,0 EXIT 1
  ONE_ERROR_LINE STDERR "options.light_direction")
linea_check(bad_samples ARGS render "${cylinder}" -o bad.png --samples 1 EXIT 2 ONE_ERROR_LINE)

# Runtime errors: exit 1, naming what is at fault.
linea_check(lines_without_map ARGS render "${cube}" -o bad.png --lines 2 EXIT 1 ONE_ERROR_LINE
  STDERR "options.lines")
linea_check(bspline_deviation ARGS render "${cylinder}" -o bad.png --map deviation
  --reference "${cube}" EXIT 1 ONE_ERROR_LINE STDERR "DEVIATION")
linea_check(missing_reference ARGS render "${cube}" -o bad.png --map deviation
  --reference no-such-mesh.obj EXIT 1 ONE_ERROR_LINE STDERR "no-such-mesh.obj")
linea_check(missing_bspline ARGS render no-such.bspline -o bad.png EXIT 1 ONE_ERROR_LINE
  STDERR "no-such.bspline")
if(EXISTS "${WORK_DIR}/bad.png")
  linea_check_fail(bad_no_file "a refused or failed command wrote bad.png")
endif()

linea_check_finish()
