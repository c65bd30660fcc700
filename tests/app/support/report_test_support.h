// Running the dkgrasp binary (DKGRASP_BINARY) for the report, batch and browser tests, and
// reading what it wrote.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace dk::test {

/// How a run ended and what it printed.
struct RunResult {
  int status = -1;  ///< as waitpid reports it; -1 when the process could not start
  std::string out;  ///< stdout
  std::string err;  ///< stderr
  /// The exit code, or -1 when killed by a signal (a timeout exits 124).
  int code() const;
};

/// Runs `program` with `args` under `timeout -k 5 <seconds>` with OMP_NUM_THREADS=1 (two shared
/// cores), stdin from /dev/null; stdout and stderr are captured through files in `scratch`.
RunResult runProgram(const std::string& program, const std::vector<std::string>& args,
                     const std::filesystem::path& scratch, int seconds = 300);

/// runProgram for the dkgrasp binary.
RunResult runDkgrasp(const std::vector<std::string>& args, const std::filesystem::path& scratch,
                     int seconds = 300);

/// Starts dkgrasp with `args` in a process group of its own (so that it and its workers can
/// be killed together), output to files in `scratch`. Returns its pid (= the group's id).
pid_t startDkgrasp(const std::vector<std::string>& args, const std::filesystem::path& scratch);

/// The file's bytes ("" when it cannot be read).
std::string readFile(const std::filesystem::path& path);

/// An empty folder for the current test under the temporary folder, removed first if present.
std::filesystem::path freshTestDir(const std::string& suite);

/// The full path of `program` on PATH, or "" when it is not there.
std::string findOnPath(const std::string& program);

/// The relative link targets of an HTML page (href= and src= values) or, for a .md file, of
/// Markdown links ](...); entities and %XX decoded, #fragments removed.
std::vector<std::string> pageLinks(const std::filesystem::path& page);

}  // namespace dk::test
