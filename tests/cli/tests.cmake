# CLI tests: run the built `linea` command through cmake -P scripts that check exit
# status, output text, report.json and the files written (tests/cli/test_*.cmake).
if(NOT TARGET linea_cli)
  return()
endif()
if(CMAKE_VERSION VERSION_LESS 3.19)
  message(WARNING "the cli.* tests need CMake >= 3.19 (string(JSON)); they are not added")
  return()
endif()

foreach(cli_test demo info refine render render_analysis errors sweep sweep_invalid sweep_usage charline charline_subdiv model bspline_model)
  add_test(NAME cli.${cli_test}
    COMMAND "${CMAKE_COMMAND}"
            "-DLINEA=$<TARGET_FILE:linea_cli>"
            "-DDATA_DIR=${CMAKE_CURRENT_LIST_DIR}/data"
            "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/${cli_test}"
            -P "${CMAKE_CURRENT_LIST_DIR}/test_${cli_test}.cmake")
  set_tests_properties(cli.${cli_test} PROPERTIES LABELS "cli" TIMEOUT 60)
endforeach()
