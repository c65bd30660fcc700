# Many objects: each object's folder, the worker run, and the report's pages.
dkgrasp_add_stage(dkgrasp_report
  PUBLIC dkgrasp_figures
  PRIVATE OpenMP::OpenMP_CXX
  PRECOMPILE ${DKGRASP_APP_PRECOMPILE} <opencv2/core.hpp>)
target_compile_definitions(dkgrasp_report PUBLIC DKGRASP_VERSION="${PROJECT_VERSION}")
