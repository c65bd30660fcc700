# Running work: forked worker processes, an encoder thread, a progress line, process memory.
dkgrasp_add_stage(dkgrasp_jobs
  PUBLIC dkgrasp_util dkgrasp_opencv
  PRECOMPILE <opencv2/core.hpp> <string> <vector>)
