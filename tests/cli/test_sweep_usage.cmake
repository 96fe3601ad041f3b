# cli.sweep_usage: malformed --section, --directrix and --portion text is a usage error naming the option.
include("${CMAKE_CURRENT_LIST_DIR}/cli_check.cmake")
linea_check_fresh_work_dir()
linea_write_grid_obj("${WORK_DIR}/grid.obj" 10 6)
set(tent "-0.3,0,0;-0.15,0,0.4;0.15,0,0.4;0.3,0,0")
set(base sweep -i grid.obj -o out.obj --class rib)

linea_check(section_two_coordinates EXIT 2 ARGS ${base} --directrix 35,36,37
  --section "0,0;1,0,0" STDERR "--section" "point 1" ONE_ERROR_LINE)
linea_check(section_not_numbers EXIT 2 ARGS ${base} --directrix 35,36,37
  --section "0,0,0;a,b,c" STDERR "--section" "'a'" ONE_ERROR_LINE)
linea_check(section_one_point EXIT 2 ARGS ${base} --directrix 35,36,37
  --section "0,0,0" STDERR "--section" "at least 2" ONE_ERROR_LINE)
linea_check(portion_law EXIT 2 ARGS ${base} --directrix 35,36,37 --section "${tent}"
  --portion 0:linear:1 STDERR "--portion" "0:linear:1" ONE_ERROR_LINE)
linea_check(portion_missing_factor EXIT 2 ARGS ${base} --directrix 35,36,37 --section "${tent}"
  --portion 0:monotone:1 STDERR "--portion" ONE_ERROR_LINE)
linea_check(portion_start EXIT 2 ARGS ${base} --directrix 35,36,37 --section "${tent}"
  --portion x:constant:1 STDERR "--portion" "'x'" ONE_ERROR_LINE)
linea_check(directrix_text EXIT 2 ARGS ${base} --directrix 35,x,37 --section "${tent}"
  STDERR "--directrix" "'x'" ONE_ERROR_LINE)
linea_check(no_directrix EXIT 2 ARGS ${base} --section "${tent}" STDERR "--directrix" ONE_ERROR_LINE)
linea_check(unknown_class EXIT 2 ARGS sweep -i grid.obj -o out.obj --class fin
  --directrix 35,36,37 --section "${tent}" STDERR "--class" "fin" ONE_ERROR_LINE)
# Factors the behaviour would ignore are refused, not dropped.
linea_check(k_with_k0 EXIT 2 ARGS ${base} --directrix 35,36,37 --section "${tent}"
  --k 2 --k0 1 STDERR "--k" ONE_ERROR_LINE)
linea_check(k_with_monotone EXIT 2 ARGS ${base} --directrix 35,36,37 --section "${tent}"
  --behaviour monotone --k 2 STDERR "--k" ONE_ERROR_LINE)
linea_check(portion_with_constant EXIT 2 ARGS ${base} --directrix 35,36,37 --section "${tent}"
  --behaviour constant --portion 0:constant:1 STDERR "--portion" ONE_ERROR_LINE)
linea_check(negative_refine EXIT 2 ARGS ${base} --directrix 35,36,37 --section "${tent}"
  --refine -1 STDERR "--refine" ONE_ERROR_LINE)

if(EXISTS "${WORK_DIR}/out.obj")
  linea_check_fail(nothing_written "a usage error left out.obj behind")
endif()

linea_check_finish()
