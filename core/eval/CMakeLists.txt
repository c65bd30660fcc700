# The paper's evaluation protocol: matching pairs to ground truth, the a, b, c sweep and its
# selection.
dkgrasp_add_stage(dkgrasp_eval
  PUBLIC dkgrasp_grasp
  PRIVATE OpenMP::OpenMP_CXX
  PRECOMPILE ${DKGRASP_CORE_PRECOMPILE})
