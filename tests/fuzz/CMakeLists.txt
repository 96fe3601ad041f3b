# libFuzzer targets (LINEA_FUZZ=ON, clang): mesh and B-spline readers, CLI parsing, C API call sequences.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LINEA_FUZZ needs clang: configure with CC=clang CXX=clang++")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# Seed corpora, written by make_seeds.py into the build tree (nothing binary is committed).
set(LINEA_FUZZ_SEEDS "${CMAKE_CURRENT_BINARY_DIR}/seeds")
add_custom_command(OUTPUT "${LINEA_FUZZ_SEEDS}/stamp"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.py" "${LINEA_FUZZ_SEEDS}"
  COMMAND "${CMAKE_COMMAND}" -E touch "${LINEA_FUZZ_SEEDS}/stamp"
  DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.py"
  COMMENT "Writing the fuzz seed corpora")
# Model files are written by Linea itself, so their seeds come from a small program.
add_executable(make_model_seeds "${CMAKE_CURRENT_SOURCE_DIR}/make_model_seeds.cpp")
target_link_libraries(make_model_seeds PRIVATE Linea::linea)
target_include_directories(make_model_seeds PRIVATE "${PROJECT_SOURCE_DIR}/tests")
add_custom_command(OUTPUT "${LINEA_FUZZ_SEEDS}/model/stamp"
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${LINEA_FUZZ_SEEDS}/model"
  COMMAND "${CMAKE_COMMAND}" -E env ASAN_OPTIONS=verify_asan_link_order=0
          "$<TARGET_FILE:make_model_seeds>" "${LINEA_FUZZ_SEEDS}/model"
  COMMAND "${CMAKE_COMMAND}" -E touch "${LINEA_FUZZ_SEEDS}/model/stamp"
  DEPENDS make_model_seeds
  COMMENT "Writing the model-file seed corpus")
add_custom_target(fuzz_seeds ALL DEPENDS "${LINEA_FUZZ_SEEDS}/stamp" "${LINEA_FUZZ_SEEDS}/model/stamp")

set(LINEA_FUZZ_TARGETS obj ply off bspline model capi_calls cli_args)
foreach(name ${LINEA_FUZZ_TARGETS})
  add_executable(fuzz_${name} "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp")
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(fuzz_${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests")
  add_dependencies(fuzz_${name} fuzz_seeds)
endforeach()
foreach(name obj ply off bspline model capi_calls)
  target_link_libraries(fuzz_${name} PRIVATE Linea::linea)
endforeach()

# The CLI's own sources without its main(): the fuzz target parses a fake argv.
get_target_property(LINEA_CLI_SOURCES linea_cli SOURCES)
list(FILTER LINEA_CLI_SOURCES EXCLUDE REGEX "main\\.cpp$")
list(TRANSFORM LINEA_CLI_SOURCES PREPEND "${PROJECT_SOURCE_DIR}/src/cli/")
target_sources(fuzz_cli_args PRIVATE ${LINEA_CLI_SOURCES})
target_include_directories(fuzz_cli_args PRIVATE "${PROJECT_SOURCE_DIR}/src/cli")
target_link_libraries(fuzz_cli_args PRIVATE Linea::linea CLI11::CLI11 nlohmann_json::nlohmann_json)
