# app/: the command line. Joins core results and the renderer into files. Its stages:
# pipeline (the analysis of one object) -> files (what is written and read) -> jobs (workers,
# encoder thread, progress) -> figures (scenes, panels, sheets, turntables) -> report (many
# objects' pages) -> commands (one file per subcommand).
set(DKGRASP_APP_PRECOMPILE <Eigen/Core> <Eigen/Geometry> <nlohmann/json.hpp> <string> <vector>)
add_subdirectory(pipeline)
add_subdirectory(files)
add_subdirectory(jobs)
add_subdirectory(figures)
add_subdirectory(report)
add_subdirectory(commands)

# All of app/, for the binary, the benchmarks and the fuzz target.
add_library(dkgrasp_app INTERFACE)
target_link_libraries(dkgrasp_app INTERFACE dkgrasp_pipeline dkgrasp_files dkgrasp_jobs
                                            dkgrasp_figures dkgrasp_report dkgrasp_commands)

add_executable(dkgrasp main.cpp)
target_link_libraries(dkgrasp PRIVATE dkgrasp_commands dkgrasp_warnings)
