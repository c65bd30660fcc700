# The analysis of one object, every stage of core in order (pipeline.cpp), and what is built on
# it: scores of pairs from elsewhere, the evaluation against ground truth.
dkgrasp_add_stage(dkgrasp_pipeline
  PUBLIC dkgrasp_core
  PRIVATE OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json
  PRECOMPILE ${DKGRASP_APP_PRECOMPILE})
