# tests/ mirrors the source tree: one gtest executable per stage folder (tests/core/model/ tests
# core/model/ and its chart/), one *_test.cpp per concept; support/ folders hold the fixtures
# that the stages' tests share.
include(GoogleTest)

# What every test target sees: the repository root for includes, the data, the binary.
add_library(dkgrasp_test_common INTERFACE)
target_include_directories(dkgrasp_test_common INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(dkgrasp_test_common INTERFACE GTest::gtest dkgrasp_warnings)
target_compile_definitions(dkgrasp_test_common INTERFACE
  DKGRASP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  DKGRASP_SAMPLES="${PROJECT_SOURCE_DIR}/samples"
  DKGRASP_BINARY="$<TARGET_FILE:dkgrasp>"
  DKGRASP_CHECK_ANALYSIS="${PROJECT_SOURCE_DIR}/tools/check_analysis.py")
set(DKGRASP_TEST_PRECOMPILE <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry> <string> <vector>)

# dkgrasp_add_test_support(DIR LIB...): DIR/support/*.cpp (but *_test.cpp) as a library.
function(dkgrasp_add_test_support dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/support/*.cpp)
  list(FILTER sources EXCLUDE REGEX "_test\\.cpp$")
  string(REPLACE "/" "_" name ${dir})
  add_library(${name}_test_support STATIC ${sources})
  target_link_libraries(${name}_test_support PUBLIC ${ARGN} dkgrasp_test_common)
  dkgrasp_precompile(${name}_test_support ${DKGRASP_TEST_PRECOMPILE})
endfunction()

# dkgrasp_add_tests(DIR [SUBDIRS dir...] LIBS lib...): DIR/*_test.cpp as one gtest executable
# named after DIR (core/model -> core_model_tests).
function(dkgrasp_add_tests dir)
  cmake_parse_arguments(tests "" "" "SUBDIRS;LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  foreach(sub IN LISTS tests_SUBDIRS)
    file(GLOB more CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${sub}/*_test.cpp)
    list(APPEND sources ${more})
  endforeach()
  string(REPLACE "/" "_" target ${dir})
  set(target ${target}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${tests_LIBS} dkgrasp_test_common GTest::gtest_main)
  dkgrasp_precompile(${target} ${DKGRASP_TEST_PRECOMPILE})
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_LIST ${target}_list
                       PROPERTIES TIMEOUT 600)
  set_property(GLOBAL APPEND PROPERTY DKGRASP_TEST_LISTS ${target}_list)
endfunction()

dkgrasp_add_test_support(core dkgrasp_core)
dkgrasp_add_tests(core/support LIBS core_test_support)
dkgrasp_add_tests(core/mesh LIBS dkgrasp_mesh core_test_support)
dkgrasp_add_tests(core/io LIBS dkgrasp_io core_test_support)
dkgrasp_add_tests(core/model SUBDIRS chart LIBS dkgrasp_model core_test_support)
dkgrasp_add_tests(core/kernels LIBS dkgrasp_kernels core_test_support)
dkgrasp_add_tests(core/grasp LIBS dkgrasp_grasp core_test_support)
dkgrasp_add_tests(core/quality LIBS dkgrasp_quality core_test_support)
dkgrasp_add_tests(core/eval LIBS dkgrasp_eval core_test_support)

# Only the tests that decode PNGs or videos link OpenCV's codecs (0.12-0.14 s per process).
dkgrasp_add_test_support(render dkgrasp_render dkgrasp_opencv_codecs)
dkgrasp_add_tests(render/scene LIBS dkgrasp_render_scene render_test_support)
dkgrasp_add_tests(render/image LIBS dkgrasp_render_image render_test_support)
dkgrasp_add_tests(render/gl LIBS dkgrasp_render_gl render_test_support)

dkgrasp_add_test_support(app dkgrasp_core)
dkgrasp_add_tests(app/pipeline LIBS dkgrasp_pipeline dkgrasp_files app_test_support core_test_support
                                    OpenMP::OpenMP_CXX)
dkgrasp_add_tests(app/figures LIBS dkgrasp_figures app_test_support dkgrasp_opencv_codecs)
dkgrasp_add_tests(app/report LIBS dkgrasp_report app_test_support dkgrasp_opencv_codecs)
dkgrasp_add_tests(app/commands LIBS dkgrasp_commands app_test_support dkgrasp_opencv_codecs)

# Environment, labels and serial runs by test name (test_properties.cmake), once every list is
# discovered.
get_property(test_lists GLOBAL PROPERTY DKGRASP_TEST_LISTS)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/test_properties_include.cmake
     "set(dkgrasp_test_lists \"${test_lists}\")\n"
     "include(\"${CMAKE_CURRENT_SOURCE_DIR}/test_properties.cmake\")\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
             ${CMAKE_CURRENT_BINARY_DIR}/test_properties_include.cmake)

# The house limits on file and function length (docs/design.md), checked on every run so that
# a file does not grow back into seven concerns unnoticed.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME CodeSize.FilesAndFunctionsStayShort
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/code_size.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
