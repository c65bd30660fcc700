#include "render/image/image_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

namespace dk::render {

namespace {

std::string systemError(const std::string& path, const char* what) {
  return path + ": " + what + ": " + std::strerror(errno);
}

}  // namespace

std::vector<unsigned char> encodePng(const cv::Mat& image, PngMode mode) {
  if (image.empty() || image.depth() != CV_8U ||
      (image.channels() != 1 && image.channels() != 3 && image.channels() != 4)) {
    throw std::invalid_argument("encodePng: need a non-empty 8-bit image with 1, 3 or 4 channels");
  }
  std::vector<unsigned char> bytes;
  // OpenCV picks its speed-tuned path (Sub filter only, level 1, RLE) exactly when no level is
  // given; giving any level switches libpng to adaptive filtering, which is what costs time.
  std::vector<int> parameters;
  if (mode == PngMode::kCompact) {
    parameters = {cv::IMWRITE_PNG_COMPRESSION, 6, cv::IMWRITE_PNG_STRATEGY,
                  cv::IMWRITE_PNG_STRATEGY_RLE};
  }
  if (!cv::imencode(".png", image, bytes, parameters)) {
    throw std::runtime_error("encodePng: OpenCV could not encode the image");
  }
  return bytes;
}

void writePng(const std::string& path, const cv::Mat& image, PngMode mode) {
  std::vector<unsigned char> bytes;
  try {
    bytes = encodePng(image, mode);
  } catch (const std::exception& error) {
    throw std::runtime_error(path + ": " + error.what());
  }
  // A hidden sibling of the target, so the rename stays within one file system.
  const size_t slash = path.find_last_of('/');
  const std::string directory = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  if (name.empty()) throw std::runtime_error(path + ": not a file name");
  std::string temporary = directory + "." + name + ".tmp-XXXXXX";
  const int fd = mkstemp(temporary.data());
  if (fd < 0) throw std::runtime_error(systemError(path, "cannot create a temporary file"));

  auto fail = [&](const char* what) {
    const std::string message = systemError(path, what);
    ::close(fd);
    ::unlink(temporary.c_str());
    throw std::runtime_error(message);
  };
  // mkstemp makes the file private (0600); figures are meant to be shared like any output.
  if (::fchmod(fd, 0644) != 0) fail("cannot set permissions");
  size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed");
    }
    written += static_cast<size_t>(n);
  }
  // No fsync: the rename is there so readers never see a partial file, not for crash safety,
  // and a sync per figure would dominate the time of a batch.
  if (::close(fd) != 0) {
    const std::string message = systemError(path, "close failed");
    ::unlink(temporary.c_str());
    throw std::runtime_error(message);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string message = systemError(path, "cannot rename the temporary file");
    ::unlink(temporary.c_str());
    throw std::runtime_error(message);
  }
}

}  // namespace dk::render
