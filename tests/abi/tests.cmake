# ABI tests: the public header compiles as strict C99 and C++17, the shared object
# exports exactly the declared linea_* functions under the right SONAME, a C99
# program drives the C API, and the ABI stays compatible with tests/abi/linea.abi.
set(LINEA_ABI_TEST_DIR "${CMAKE_CURRENT_LIST_DIR}")
set(LINEA_PUBLIC_HEADER "${PROJECT_SOURCE_DIR}/include/linea/linea.h")
# cmake/LineaAbi.cmake belongs in the top-level CMakeLists.txt (right after
# add_subdirectory(src)); it has an include guard, so this is a no-op then.
include("${PROJECT_SOURCE_DIR}/cmake/LineaAbi.cmake")
find_package(Python3 COMPONENTS Interpreter)
find_program(LINEA_BASH bash)

# --- abi.header_c99: linea.h alone, as pedantic C99 and as C++17 -------------------------
add_test(NAME abi.header_c99
  COMMAND "${LINEA_BASH}" "${LINEA_ABI_TEST_DIR}/check_header.sh"
          "${CMAKE_C_COMPILER}" "${CMAKE_CXX_COMPILER}" "${PROJECT_SOURCE_DIR}/include"
          "${CMAKE_CURRENT_BINARY_DIR}/abi-header")
set_tests_properties(abi.header_c99 PROPERTIES LABELS "abi")

# --- abi.exported_symbols: dynamic symbols == LINEA_API declarations, SONAME ---------------
if(Python3_Interpreter_FOUND)
  add_test(NAME abi.exported_symbols
    COMMAND "${Python3_EXECUTABLE}" "${LINEA_ABI_TEST_DIR}/check_exports.py"
            --library "$<TARGET_FILE:linea>"
            --header "${LINEA_PUBLIC_HEADER}"
            --abi-major "${LINEA_ABI_MAJOR}"
            --nm "${CMAKE_NM}" --readelf "${CMAKE_READELF}")
  set_tests_properties(abi.exported_symbols PROPERTIES LABELS "abi")
else()
  message(WARNING "python3 not found: abi.exported_symbols is not added")
endif()

# --- capi.c_program: the C API from a C99 program ------------------------------------------
add_executable(capi_c_program "${PROJECT_SOURCE_DIR}/tests/capi/c_api_test.c")
target_link_libraries(capi_c_program PRIVATE Linea::linea)
if(UNIX)
  target_link_libraries(capi_c_program PRIVATE m)  # fabs, sqrt
endif()
set_target_properties(capi_c_program PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                                C_EXTENSIONS OFF)
target_compile_options(capi_c_program PRIVATE -Wall -Wextra -pedantic -Werror)
add_test(NAME capi.c_program COMMAND capi_c_program)
set_tests_properties(capi.c_program PROPERTIES LABELS "capi")

# --- abi.compatible: abidiff against the stored baseline ------------------------------------
if(LINEA_ABIDW AND LINEA_ABIDIFF AND Python3_Interpreter_FOUND AND LINEA_ABI_DEBUG_INFO)
  add_test(NAME abi.compatible
    COMMAND "${Python3_EXECUTABLE}" "${LINEA_ABI_TEST_DIR}/check_abi.py" compare
            --abidw "${LINEA_ABIDW}" --abidiff "${LINEA_ABIDIFF}"
            --library "$<TARGET_FILE:linea>"
            --headers-dir "${PROJECT_SOURCE_DIR}/include/linea"
            --source-dir "${PROJECT_SOURCE_DIR}"
            --header "${LINEA_PUBLIC_HEADER}"
            --baseline "${LINEA_ABI_TEST_DIR}/linea.abi"
            --suppressions "${LINEA_ABI_TEST_DIR}/linea.abignore"
            --workdir "${CMAKE_CURRENT_BINARY_DIR}/abi-compatible")
  set_tests_properties(abi.compatible PROPERTIES LABELS "abi" TIMEOUT 300)
else()
  message(WARNING "abi.compatible is not added: it needs abidw and abidiff (Debian package "
                  "abigail-tools, see scripts/install-deps.sh), python3 and LINEA_ABI_DEBUG_INFO=ON")
endif()

# --- abi.bad_input_coverage: every LINEA_API function has a tests/capi/test_bad_input_*.cpp call ---
if(Python3_Interpreter_FOUND)
  add_test(NAME abi.bad_input_coverage
    COMMAND "${Python3_EXECUTABLE}" "${LINEA_ABI_TEST_DIR}/check_bad_input_coverage.py"
            --header "${LINEA_PUBLIC_HEADER}" --tests-dir "${PROJECT_SOURCE_DIR}/tests/capi")
  set_tests_properties(abi.bad_input_coverage PROPERTIES LABELS "abi")
endif()
