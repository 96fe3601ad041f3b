# The Doxygen reference of the public C API (include/linea/linea.h): target `docs`,
# and the ctest entry docs.doxygen that fails on any Doxygen warning.
find_package(Doxygen)
if(NOT DOXYGEN_FOUND)
  message(WARNING "Doxygen not found: the docs target and docs.doxygen are not added "
                  "(install the Debian package doxygen, see scripts/install-deps.sh)")
  return()
endif()

# One Doxyfile for the `docs` target, one for the test, so they never write the same files.
function(linea_doxyfile output_dir doxyfile warn_log)
  set(LINEA_DOXYGEN_OUTPUT "${output_dir}")
  set(LINEA_DOXYGEN_WARN_LOG "${warn_log}")
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/Doxyfile.in" "${doxyfile}" @ONLY)
endfunction()

# The `docs` target prints warnings (WARN_LOGFILE empty: stderr) and fails on any.
linea_doxyfile("${CMAKE_CURRENT_BINARY_DIR}/reference" "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile" "")
add_custom_target(docs
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${CMAKE_CURRENT_BINARY_DIR}/reference"
  COMMAND Doxygen::doxygen "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile"
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
  COMMENT "Doxygen: C API reference in ${CMAKE_CURRENT_BINARY_DIR}/reference/html"
  SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/Doxyfile.in" "${PROJECT_SOURCE_DIR}/include/linea/linea.h"
  VERBATIM)

if(LINEA_BUILD_TESTS)
  set(_linea_docs_test_dir "${CMAKE_CURRENT_BINARY_DIR}/docs-test")
  linea_doxyfile("${_linea_docs_test_dir}" "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile.test"
                 "${_linea_docs_test_dir}/doxygen-warnings.log")
  add_test(NAME docs.doxygen
    COMMAND "${CMAKE_COMMAND}"
            -DDOXYGEN=$<TARGET_FILE:Doxygen::doxygen>
            -DDOXYFILE=${CMAKE_CURRENT_BINARY_DIR}/Doxyfile.test
            -DOUTPUT_DIR=${_linea_docs_test_dir}
            -DWARN_LOG=${_linea_docs_test_dir}/doxygen-warnings.log
            -P "${CMAKE_CURRENT_SOURCE_DIR}/run_doxygen.cmake"
    WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
  set_tests_properties(docs.doxygen PROPERTIES LABELS "docs" TIMEOUT 300)
endif()
