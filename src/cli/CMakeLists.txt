# The `linea` command: a host of the SDK that uses only the public C API (Linea::linea).
add_executable(linea_cli
  main.cpp
  command_info.cpp
  command_refine.cpp
  command_render.cpp
  command_sweep.cpp
  command_demo.cpp
  command_charline.cpp
  charline_report.cpp
  charline_subdiv.cpp
  command_apply.cpp
  command_edit.cpp
  edit_settings.cpp
  command_history.cpp
  model_files.cpp
  model_kind.cpp
  bspline_history.cpp
  bspline_edit.cpp
  charline_edit_spec.cpp
  demo_models.cpp
  demo_steps.cpp
  enum_names.cpp
  option_checks.cpp
  info_report.cpp
  json_file.cpp
  point_stats.cpp
  surface_queries.cpp
  sweep_insertion.cpp
  sweep_names.cpp
  sweep_spec.cpp
  sweep_text.cpp)
set_target_properties(linea_cli PROPERTIES
  OUTPUT_NAME linea
  CXX_STANDARD 17
  CXX_STANDARD_REQUIRED ON
  CXX_EXTENSIONS OFF)
target_compile_options(linea_cli PRIVATE -Wall -Wextra)
# No src/ include path on purpose: the CLI sees linea.h and nothing of the core.
target_link_libraries(linea_cli PRIVATE Linea::linea CLI11::CLI11 nlohmann_json::nlohmann_json)
# Installed by cmake/LineaInstall.cmake (with the rpath to the library).
