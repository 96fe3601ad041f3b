# The test suite: one GoogleTest executable per file, discovered by ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the core link the internal static library.
file(GLOB LINEA_UNIT_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp")
foreach(test_source ${LINEA_UNIT_TESTS})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(unit_${test_name} ${test_source})
  target_link_libraries(unit_${test_name} PRIVATE linea_core GTest::gtest_main)
  target_include_directories(unit_${test_name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(unit_${test_name} TEST_PREFIX "unit." DISCOVERY_TIMEOUT 60)
endforeach()

# C API tests (C++ GoogleTest) link the shared library, as a host would.
file(GLOB LINEA_CAPI_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/capi/test_*.cpp")
foreach(test_source ${LINEA_CAPI_TESTS})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(capi_${test_name} ${test_source})
  target_link_libraries(capi_${test_name} PRIVATE Linea::linea GTest::gtest_main)
  target_include_directories(capi_${test_name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(capi_${test_name} TEST_PREFIX "capi." DISCOVERY_TIMEOUT 60)
endforeach()

file(GLOB LINEA_TEST_CMAKE CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*/tests.cmake")
foreach(extra ${LINEA_TEST_CMAKE})
  include(${extra})
endforeach()
