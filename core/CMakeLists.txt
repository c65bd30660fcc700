# The loader is its own target. assimp is quarantined in one file of it (mesh_loading.cpp), so
# the rest of core never sees it; the loader's own readers and checks sit beside it.
set(DKGRASP_MESH_IO_SOURCES
  mesh_loading.cpp obj_reader.cpp binary_stl_reader.cpp mesh_file_checks.cpp
  mesh_file_reading.cpp)
add_library(dkgrasp_mesh_io STATIC ${DKGRASP_MESH_IO_SOURCES})
target_include_directories(dkgrasp_mesh_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dkgrasp_mesh_io
  PUBLIC dkgrasp_core
  PRIVATE assimp::assimp dkgrasp_warnings)
dkgrasp_precompile(dkgrasp_mesh_io <Eigen/Core> <Eigen/Geometry> <string> <vector>)

# One algorithm per file; every other .cpp here belongs to the core library.
file(GLOB DKGRASP_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source IN LISTS DKGRASP_MESH_IO_SOURCES)
  list(REMOVE_ITEM DKGRASP_CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${source})
endforeach()
add_library(dkgrasp_core STATIC ${DKGRASP_CORE_SOURCES})
target_include_directories(dkgrasp_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dkgrasp_core
  PUBLIC Eigen3::Eigen
  PRIVATE embree nanoflann::nanoflann OpenMP::OpenMP_CXX Qhull::qhull_r dkgrasp_warnings)
dkgrasp_precompile(dkgrasp_core <Eigen/Core> <Eigen/Geometry> <string> <vector>)
