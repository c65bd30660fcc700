#include "render/image/image_io.h"

#include <fcntl.h>
#include <png.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace dk::render {

namespace {

std::string systemError(const std::string& path, const char* what) {
  return path + ": " + what + ": " + std::strerror(errno);
}

}  // namespace

// libpng itself rather than OpenCV's imgcodecs: loading imgcodecs (with GDAL and the other
// codecs it links) costs 0.12 s at every process start, and only PNG is ever written.
std::vector<unsigned char> encodePng(const cv::Mat& image, PngMode mode) {
  if (image.empty() || image.depth() != CV_8U ||
      (image.channels() != 1 && image.channels() != 3 && image.channels() != 4)) {
    throw std::invalid_argument("encodePng: need a non-empty 8-bit image with 1, 3 or 4 channels");
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("encodePng: libpng could not start");
  }
  std::vector<unsigned char> bytes;
  // libpng reports errors by longjmp; nothing with a destructor lives between here and there
  // but `bytes`, which is declared before the jump point.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("encodePng: libpng could not encode the image");
  }
  png_set_write_fn(
      png, &bytes,
      [](png_structp p, png_bytep data, png_size_t size) {
        auto* out = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(p));
        try {  // no exception may cross libpng's C frames
          out->insert(out->end(), data, data + size);
        } catch (...) {
          png_error(p, "out of memory");
        }
      },
      nullptr);
  const int channels = image.channels();
  const int colour = channels == 1   ? PNG_COLOR_TYPE_GRAY
                     : channels == 3 ? PNG_COLOR_TYPE_RGB
                                     : PNG_COLOR_TYPE_RGB_ALPHA;
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols),
               static_cast<png_uint_32>(image.rows), 8, colour, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // kFast: one cheap row filter (Sub) and zlib's fastest level; kCompact: libpng's adaptive
  // filters at zlib's default level. Both run-length: renders are large flat areas.
  if (mode == PngMode::kFast) {
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
    png_set_compression_level(png, Z_BEST_SPEED);
  } else {
    png_set_compression_level(png, 6);
  }
  png_set_compression_strategy(png, Z_RLE);
  png_write_info(png, info);
  if (channels > 1) png_set_bgr(png);  // OpenCV's images are BGR(A)
  for (int y = 0; y < image.rows; ++y)
    png_write_row(png, const_cast<png_bytep>(image.ptr<unsigned char>(y)));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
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
