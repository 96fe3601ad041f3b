# LINEA_SANITIZER_PRELOAD: the sanitizer runtimes a Python process must preload to load an
# instrumented liblinea.so (python3 itself is not instrumented): ThreadSanitizer's for a
# LINEA_TSAN build, AddressSanitizer's and UBSan's for a LINEA_SANITIZE build.
set(LINEA_SANITIZER_PRELOAD "")
if(LINEA_TSAN)
  set(_linea_runtimes libtsan.so)
else()
  set(_linea_runtimes libasan.so libubsan.so)
endif()
foreach(_linea_runtime ${_linea_runtimes})
  execute_process(COMMAND "${CMAKE_C_COMPILER}" -print-file-name=${_linea_runtime}
    OUTPUT_VARIABLE _linea_runtime_path OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(IS_ABSOLUTE "${_linea_runtime_path}" AND EXISTS "${_linea_runtime_path}")
    list(APPEND LINEA_SANITIZER_PRELOAD "${_linea_runtime_path}")
  endif()
endforeach()
string(REPLACE ";" ":" LINEA_SANITIZER_PRELOAD "${LINEA_SANITIZER_PRELOAD}")
