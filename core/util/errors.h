// The project's exceptions and the exit codes the command line maps them to.
#pragma once

#include <stdexcept>
#include <string>

namespace dk {

/// Documented process exit codes (README, docs/cli.md).
enum ExitCode : int {
  kExitOk = 0,
  kExitInternal = 1,  ///< a bug or an unexpected failure (a broken invariant, out of memory)
  kExitUsage = 2,     ///< bad command line: unknown flag, absurd parameter
  kExitBadInput = 3,  ///< the input file cannot be used: missing, unreadable, not a mesh, NaN, ...
  kExitPartial = 4,   ///< batch/report: some objects failed, the others were written
  kExitOutput = 5,    ///< the output folder or a file in it cannot be written
};

/// Bad input data: carries the file name so the message names it ("FILE: problem").
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& problem)
      : std::runtime_error(file + ": " + problem), file_(file), problem_(problem) {}
  const std::string& file() const { return file_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  std::string problem_;
};

/// A parameter outside its valid range, found by validation before any work is done.
class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& message) : std::runtime_error(message) {}
};

/// An output file or folder that cannot be written (permissions, disk full).
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace dk
