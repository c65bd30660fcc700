# Reading mesh files. assimp is quarantined in one file (mesh_loading.cpp), so the rest of core
# never sees it; our own readers and the checks that run before assimp sit beside it.
dkgrasp_add_stage(dkgrasp_io
  PUBLIC dkgrasp_mesh
  PRIVATE assimp::assimp
  PRECOMPILE ${DKGRASP_CORE_PRECOMPILE})
