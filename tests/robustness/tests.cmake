# The robustness sweep (a command, not a ctest entry: the meshes it reads are not part of Linea).
add_executable(robustness_sweep "${CMAKE_CURRENT_LIST_DIR}/robustness_sweep.cpp")
target_link_libraries(robustness_sweep PRIVATE Linea::linea)
set_target_properties(robustness_sweep PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests/robustness")
