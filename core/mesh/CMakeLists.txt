# The triangle mesh and what every later stage asks of it: cleaning and repair, topology, the
# unit frame, closest-point and ray queries (Embree), surface samples.
dkgrasp_add_stage(dkgrasp_mesh
  PUBLIC dkgrasp_util Eigen3::Eigen
  PRIVATE embree
  PRECOMPILE ${DKGRASP_CORE_PRECOMPILE})
