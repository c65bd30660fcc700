# Votes, Direction Kernels and their regions (the Simplified Normal Representation), and the
# safety distance of a contact.
dkgrasp_add_stage(dkgrasp_kernels
  PUBLIC dkgrasp_model
  PRIVATE nanoflann::nanoflann OpenMP::OpenMP_CXX
  PRECOMPILE ${DKGRASP_CORE_PRECOMPILE})
