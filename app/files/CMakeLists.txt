# What is written and read: analysis.json, score.json, model.ply, pair files, the evaluation
# dataset, and the atomic file writing everything uses.
dkgrasp_add_stage(dkgrasp_files
  PUBLIC dkgrasp_pipeline nlohmann_json::nlohmann_json
  PRECOMPILE ${DKGRASP_APP_PRECOMPILE})
