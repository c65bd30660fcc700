# The Ferrari–Canny ε of a grasp on the input surface (Qhull), and ε-optimal ground truth.
dkgrasp_add_stage(dkgrasp_quality
  PUBLIC dkgrasp_mesh
  PRIVATE Qhull::qhull_r OpenMP::OpenMP_CXX
  PRECOMPILE ${DKGRASP_CORE_PRECOMPILE})
