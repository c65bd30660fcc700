# app/: the command line. Joins core results and the renderer into files.
file(GLOB DKGRASP_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM DKGRASP_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(dkgrasp_app STATIC ${DKGRASP_APP_SOURCES})
target_include_directories(dkgrasp_app PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(dkgrasp_app PUBLIC DKGRASP_VERSION="${PROJECT_VERSION}"
                                              DKGRASP_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")
target_link_libraries(dkgrasp_app
  PUBLIC dkgrasp_core dkgrasp_mesh_io dkgrasp_render nlohmann_json::nlohmann_json CLI11::CLI11
  PRIVATE OpenMP::OpenMP_CXX dkgrasp_warnings)
dkgrasp_precompile(dkgrasp_app <Eigen/Core> <Eigen/Geometry> <nlohmann/json.hpp> <CLI/CLI.hpp>
                   <opencv2/core.hpp> <string> <vector>)

add_executable(dkgrasp main.cpp)
target_link_libraries(dkgrasp PRIVATE dkgrasp_app dkgrasp_warnings)
