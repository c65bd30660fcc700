# core/: pure geometry. Knows nothing of GL, images or the command line.

# assimp is quarantined in its own target (one file), so the rest of core never sees it.
add_library(dkgrasp_mesh_io STATIC mesh_loading.cpp)
target_include_directories(dkgrasp_mesh_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dkgrasp_mesh_io
  PUBLIC dkgrasp_core
  PRIVATE assimp::assimp dkgrasp_warnings)

# One algorithm per file; every .cpp here except the loader belongs to the core library.
file(GLOB DKGRASP_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM DKGRASP_CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mesh_loading.cpp)
add_library(dkgrasp_core STATIC ${DKGRASP_CORE_SOURCES})
target_include_directories(dkgrasp_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dkgrasp_core
  PUBLIC Eigen3::Eigen
  PRIVATE embree nanoflann::nanoflann OpenMP::OpenMP_CXX Qhull::qhull_r dkgrasp_warnings)
