# tests/ mirrors the source tree: one gtest executable per layer, one *_test.cpp per concept.
include(GoogleTest)

set(DKGRASP_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(DKGRASP_SAMPLES ${PROJECT_SOURCE_DIR}/samples)

function(dkgrasp_add_test_dir dir)
  # *_test.cpp files and the shared fixtures beside them (e.g. test_shapes.cpp).
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target ${dir}_tests)
  add_executable(${target} ${sources})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest_main dkgrasp_warnings)
  dkgrasp_precompile(${target} <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry> <string> <vector>)
  target_compile_definitions(${target} PRIVATE
    DKGRASP_TEST_DATA="${DKGRASP_TEST_DATA}"
    DKGRASP_SAMPLES="${DKGRASP_SAMPLES}"
    DKGRASP_BINARY="$<TARGET_FILE:dkgrasp>"
    DKGRASP_CHECK_ANALYSIS="${PROJECT_SOURCE_DIR}/tools/check_analysis.py")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_LIST ${target}_list
                       PROPERTIES TIMEOUT 600)
  set_property(GLOBAL APPEND PROPERTY DKGRASP_TEST_LISTS ${target}_list)
endfunction()

dkgrasp_add_test_dir(core dkgrasp_core dkgrasp_mesh_io)
dkgrasp_add_test_dir(render dkgrasp_render)
dkgrasp_add_test_dir(app dkgrasp_app OpenMP::OpenMP_CXX)

# Environment, labels and serial runs by test name (test_properties.cmake), once every list is
# discovered.
get_property(test_lists GLOBAL PROPERTY DKGRASP_TEST_LISTS)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/test_properties_include.cmake
     "set(dkgrasp_test_lists \"${test_lists}\")\n"
     "include(\"${CMAKE_CURRENT_SOURCE_DIR}/test_properties.cmake\")\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
             ${CMAKE_CURRENT_BINARY_DIR}/test_properties_include.cmake)
