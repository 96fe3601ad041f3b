# Nasty meshes (made in code): each loads and survives refinement and feature insertion, or is refused.
add_executable(nasty_test_nasty_meshes "${CMAKE_CURRENT_LIST_DIR}/test_nasty_meshes.cpp")
target_link_libraries(nasty_test_nasty_meshes PRIVATE Linea::linea GTest::gtest_main)
target_include_directories(nasty_test_nasty_meshes PRIVATE "${PROJECT_SOURCE_DIR}/tests")
gtest_discover_tests(nasty_test_nasty_meshes TEST_PREFIX "nasty." DISCOVERY_TIMEOUT 60)
