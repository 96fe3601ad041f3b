# Install tests: install the build tree into a scratch prefix and build samples/ against it.
find_program(LINEA_BASH bash)
find_program(LINEA_PKG_CONFIG pkg-config)
if(NOT LINEA_BASH OR NOT LINEA_PKG_CONFIG)
  message(WARNING "install.consume_package needs bash and pkg-config; the test is not added")
  return()
endif()

if(TARGET linea_cli)
  set(_linea_expect_cli 1)
else()
  set(_linea_expect_cli 0)
endif()
set(_linea_install_flags)
# Programs that load an instrumented liblinea.so must carry the sanitizer runtime.
if(LINEA_SANITIZE)
  set(_linea_install_flags -fsanitize=address,undefined -fno-omit-frame-pointer)
elseif(LINEA_TSAN)
  set(_linea_install_flags -fsanitize=thread -fno-omit-frame-pointer)
endif()

add_test(NAME install.consume_package
  COMMAND "${LINEA_BASH}" "${CMAKE_CURRENT_LIST_DIR}/consume_package.sh"
          "${CMAKE_BINARY_DIR}" "${PROJECT_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/test-install"
          "${CMAKE_COMMAND}" "${CMAKE_C_COMPILER}" "${LINEA_ABI_MAJOR}" "${_linea_expect_cli}"
          ${_linea_install_flags})
# Sample 07 runs on the Python of the bindings (bindings/python); an instrumented library
# needs the sanitizer runtimes preloaded into it.
set(_linea_install_env "LINEA_PYTHON3=${LINEA_PYTHON3}")
if(LINEA_SANITIZE OR LINEA_TSAN)
  include("${PROJECT_SOURCE_DIR}/bindings/python/sanitizer_preload.cmake")
  list(APPEND _linea_install_env "LINEA_PYTHON_PRELOAD=${LINEA_SANITIZER_PRELOAD}")
endif()
# Two runs at once would install over each other.
set_tests_properties(install.consume_package PROPERTIES
  ENVIRONMENT "${_linea_install_env}"
  RESOURCE_LOCK linea_test_install
  TIMEOUT 300
  LABELS "install")
