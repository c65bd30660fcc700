# What every stage shares: the exceptions for bad input and bad options, numbers as text, a
# stopwatch for the stages' timings.
dkgrasp_add_stage(dkgrasp_util
  PRECOMPILE <string>)
