# Analysis results as pictures: the display mesh, one builder per panel, the sheet and the
# candidates, turntables and their layers, the precision-recall plot.
dkgrasp_add_stage(dkgrasp_figures
  PUBLIC dkgrasp_pipeline dkgrasp_files dkgrasp_jobs dkgrasp_render
  PRIVATE OpenMP::OpenMP_CXX
  PRECOMPILE ${DKGRASP_APP_PRECOMPILE} <opencv2/core.hpp>)
