# LINEA_SANITIZER_PRELOAD: the sanitizer runtimes a Python process must preload to load an
# AddressSanitizer/UBSan build of liblinea.so (python3 itself is not instrumented).
set(LINEA_SANITIZER_PRELOAD "")
foreach(_linea_runtime libasan.so libubsan.so)
  execute_process(COMMAND "${CMAKE_C_COMPILER}" -print-file-name=${_linea_runtime}
    OUTPUT_VARIABLE _linea_runtime_path OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(IS_ABSOLUTE "${_linea_runtime_path}" AND EXISTS "${_linea_runtime_path}")
    list(APPEND LINEA_SANITIZER_PRELOAD "${_linea_runtime_path}")
  endif()
endforeach()
string(REPLACE ";" ":" LINEA_SANITIZER_PRELOAD "${LINEA_SANITIZER_PRELOAD}")
