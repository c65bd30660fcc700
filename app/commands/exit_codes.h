// The process exit codes of dkgrasp (README, docs/cli.md).
#pragma once

namespace dk {

/// Documented process exit codes.
enum ExitCode : int {
  kExitOk = 0,
  kExitInternal = 1,  ///< a bug or an unexpected failure (a broken invariant, out of memory)
  kExitUsage = 2,     ///< bad command line: unknown flag, absurd parameter
  kExitBadInput = 3,  ///< the input file cannot be used: missing, unreadable, not a mesh, NaN, ...
  kExitPartial = 4,   ///< batch/report: some objects failed, the others were written
  kExitOutput = 5,    ///< the output folder or a file in it cannot be written
};

}  // namespace dk
