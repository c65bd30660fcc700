// Writing outputs so that a failure never leaves a partial file behind.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace dk {

/// An output file or folder that cannot be written (permissions, disk full).
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& message) : std::runtime_error(message) {}
};

/// Writes `bytes` to `<path>.tmp-<pid>` in the same directory, then renames it onto `path`
/// (atomic on POSIX). Throws OutputError naming the file when it cannot.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

/// `text` with control characters (a newline, a terminal escape) written as \xNN, so that an
/// error or warning naming any file stays one line on stderr.
std::string printableLine(std::string_view text);

/// The output folder used when none is given: `dkgrasp-out/<mesh file stem>`.
std::filesystem::path defaultOutputDir(const std::string& mesh_path);

/// Creates `dir` (and parents). Throws OutputError naming it when it cannot.
void ensureDirectory(const std::filesystem::path& dir);

}  // namespace dk
