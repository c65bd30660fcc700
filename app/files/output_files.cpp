#include "app/files/output_files.h"

#include <unistd.h>

#include <cstdio>
#include <stdexcept>
#include <system_error>

#include "core/util/errors.h"

namespace dk {

void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes) {
  std::filesystem::path tmp = path;
  tmp += ".tmp-" + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw OutputError(path.string() + ": cannot create the file");
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    std::remove(tmp.c_str());
    throw OutputError(path.string() + ": write failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw OutputError(path.string() + ": cannot rename into place: " + ec.message());
  }
}

std::string printableLine(std::string_view text) {
  std::string out;
  for (const unsigned char c : text) {
    if (c < 0x20 || c == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
      out += escaped;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::filesystem::path defaultOutputDir(const std::string& mesh_path) {
  return std::filesystem::path("dkgrasp-out") / std::filesystem::path(mesh_path).stem();
}

void ensureDirectory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw OutputError(dir.string() + ": cannot create the output folder" +
                      (ec ? ": " + ec.message() : std::string()));
}

}  // namespace dk
