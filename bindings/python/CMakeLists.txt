# The `linea` Python package (ctypes over the C ABI): its pytest suite and its install rule.
#
# Installed into <prefix>/${LINEA_INSTALL_PYTHONDIR}/linea with a small _install_layout.py
# that tells the package where liblinea.so.MAJOR is, relative to itself.

# Debian's interpreter first: it is the one with python3-pytest and python3-numpy.
find_program(LINEA_PYTHON3 NAMES python3 PATHS /usr/bin /bin NO_DEFAULT_PATH)
find_program(LINEA_PYTHON3 NAMES python3)

# Debian's python3 looks in <prefix>/lib/python3.X/dist-packages for prefix /usr/local (the
# default); other prefixes go on PYTHONPATH (docs/python.md).
set(_linea_python_dir "lib/python3/dist-packages")
if(LINEA_PYTHON3)
  execute_process(COMMAND "${LINEA_PYTHON3}" -c
                          "import sys; print('python%d.%d' % sys.version_info[:2])"
    OUTPUT_VARIABLE _linea_python_version OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _linea_rc)
  if(_linea_rc EQUAL 0)
    set(_linea_python_dir "lib/${_linea_python_version}/dist-packages")
  endif()
endif()
set(LINEA_INSTALL_PYTHONDIR "${_linea_python_dir}"
    CACHE STRING "Where the linea Python package is installed, relative to the prefix")

# The library's path seen from the installed package directory, e.g. ../../../liblinea.so.0.
file(RELATIVE_PATH _linea_package_to_lib "/prefix/${LINEA_INSTALL_PYTHONDIR}/linea"
     "/prefix/${CMAKE_INSTALL_LIBDIR}")
string(REGEX REPLACE "/$" "" _linea_package_to_lib "${_linea_package_to_lib}")
set(_linea_layout "${CMAKE_CURRENT_BINARY_DIR}/_install_layout.py")
file(WRITE "${_linea_layout}"
  "\"\"\"Where liblinea.so is in the installed layout, relative to this package (written by CMake).\"\"\"\n"
  "LIBRARY_FROM_PACKAGE = \"${_linea_package_to_lib}/liblinea.so.${LINEA_ABI_MAJOR}\"\n")

install(DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/linea"
  DESTINATION "${LINEA_INSTALL_PYTHONDIR}"
  COMPONENT Linea_Python
  FILES_MATCHING PATTERN "*.py"
  PATTERN "__pycache__" EXCLUDE)
install(FILES "${_linea_layout}"
  DESTINATION "${LINEA_INSTALL_PYTHONDIR}/linea"
  COMPONENT Linea_Python)

if(NOT LINEA_BUILD_TESTS)
  return()
endif()
if(NOT LINEA_PYTHON3)
  message(WARNING "python3 not found: the python.* tests are not added")
  return()
endif()
execute_process(COMMAND "${LINEA_PYTHON3}" -c "import pytest"
  RESULT_VARIABLE _linea_no_pytest OUTPUT_QUIET ERROR_QUIET)
if(_linea_no_pytest)
  message(WARNING "${LINEA_PYTHON3} has no pytest (scripts/install-deps.sh installs "
                  "python3-pytest): the python.* tests are not added")
  return()
endif()

set(_linea_python_env
  "LINEA_LIBRARY=$<TARGET_FILE:linea>"
  "LINEA_HEADER=${PROJECT_SOURCE_DIR}/include/linea/linea.h"
  "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}"
  "PYTHONDONTWRITEBYTECODE=1")
if(LINEA_SANITIZE OR LINEA_TSAN)
  include("${CMAKE_CURRENT_SOURCE_DIR}/sanitizer_preload.cmake")
  list(APPEND _linea_python_env "LD_PRELOAD=${LINEA_SANITIZER_PRELOAD}" "ASAN_OPTIONS=detect_leaks=0")
endif()
set(_linea_pytest "${LINEA_PYTHON3}" -m pytest -q -p no:cacheprovider
    "${CMAKE_CURRENT_SOURCE_DIR}/tests")

# With numpy (results are numpy arrays), and with numpy hidden (plain lists).
add_test(NAME python.pytest COMMAND ${_linea_pytest}
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(python.pytest PROPERTIES
  ENVIRONMENT "${_linea_python_env};LINEA_TEST_EXPECT_NUMPY=1" LABELS "python" TIMEOUT 300)
add_test(NAME python.pytest_without_numpy COMMAND ${_linea_pytest}
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(python.pytest_without_numpy PROPERTIES
  ENVIRONMENT "${_linea_python_env};LINEA_TEST_HIDE_NUMPY=1" LABELS "python" TIMEOUT 300)
