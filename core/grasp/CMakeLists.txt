# Contact pairs: the six features and F, the exact ranked search (both strategies), the
# gripper's reach, and the synthesis that runs them on a model.
dkgrasp_add_stage(dkgrasp_grasp
  PUBLIC dkgrasp_kernels
  PRECOMPILE ${DKGRASP_CORE_PRECOMPILE})
