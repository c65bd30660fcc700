# core/: pure geometry, one library per stage of the method (docs/design.md). A stage links only
# the stages before it: util -> mesh -> io; mesh -> model -> kernels -> grasp; mesh -> quality;
# grasp -> eval.
set(DKGRASP_CORE_PRECOMPILE <Eigen/Core> <Eigen/Geometry> <string> <vector>)
add_subdirectory(util)
add_subdirectory(mesh)
add_subdirectory(io)
add_subdirectory(model)
add_subdirectory(kernels)
add_subdirectory(grasp)
add_subdirectory(quality)
add_subdirectory(eval)

# The whole engine, for programs and tests that use all of it.
add_library(dkgrasp_core INTERFACE)
target_link_libraries(dkgrasp_core INTERFACE dkgrasp_util dkgrasp_mesh dkgrasp_io dkgrasp_model dkgrasp_kernels
                                             dkgrasp_grasp dkgrasp_quality dkgrasp_eval)
