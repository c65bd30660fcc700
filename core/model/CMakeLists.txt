# The MWS model: TI, its implosion onto S (TR) with the fold repair, node normals, wave-fronts
# and cone curvature; chart/ holds the spherical fallback of the fit (spec §3), which fits
# through the same TI hierarchy, so it is part of this stage's library.
dkgrasp_add_stage(dkgrasp_model
  SUBDIRS chart
  PUBLIC dkgrasp_mesh
  PRIVATE nanoflann::nanoflann OpenMP::OpenMP_CXX
  PRECOMPILE ${DKGRASP_CORE_PRECOMPILE})
