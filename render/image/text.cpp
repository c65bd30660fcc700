#include "render/image/text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace dk::render {

namespace {

constexpr char32_t kReplacement = 0xFFFD;
constexpr size_t kMaxCachedGlyphs = 20000;

// FreeType's 26.6 fixed point: 64 units per pixel.
long toFixed(double pixels) { return std::lround(pixels * 64.0); }
int floorPixels(long fixed) { return static_cast<int>(fixed >> 6); }
int ceilPixels(long fixed) { return static_cast<int>((fixed + 63) >> 6); }
int roundPixels(long fixed) { return static_cast<int>((fixed + 32) >> 6); }

struct Glyph {
  cv::Mat coverage;  // CV_8UC1, one byte of coverage per pixel
  int left = 0;      // pen position to the bitmap's left edge, pixels
  int top = 0;       // baseline to the bitmap's top edge, pixels (up is positive)
  long advance = 0;  // 26.6
};

struct PlacedGlyph {
  const Glyph* glyph;
  long pen_x;  // 26.6, from the line start
};

struct Line {
  std::vector<PlacedGlyph> glyphs;
  long width = 0;  // 26.6
};

}  // namespace

std::u32string decodeUtf8(std::string_view utf8) {
  std::u32string out;
  out.reserve(utf8.size());
  size_t i = 0;
  while (i < utf8.size()) {
    const auto lead = static_cast<unsigned char>(utf8[i]);
    int length = 0;
    char32_t value = 0;
    char32_t minimum = 0;
    if (lead < 0x80) {
      out.push_back(lead);
      ++i;
      continue;
    } else if ((lead & 0xE0) == 0xC0) {
      length = 2, value = lead & 0x1F, minimum = 0x80;
    } else if ((lead & 0xF0) == 0xE0) {
      length = 3, value = lead & 0x0F, minimum = 0x800;
    } else if ((lead & 0xF8) == 0xF0) {
      length = 4, value = lead & 0x07, minimum = 0x10000;
    } else {
      out.push_back(kReplacement);
      ++i;
      continue;
    }
    int consumed = 1;
    bool valid = true;
    for (; consumed < length; ++consumed) {
      if (i + consumed >= utf8.size() ||
          (static_cast<unsigned char>(utf8[i + consumed]) & 0xC0) != 0x80) {
        valid = false;
        break;
      }
      value = (value << 6) | (static_cast<unsigned char>(utf8[i + consumed]) & 0x3F);
    }
    // Overlong forms, UTF-16 surrogates and values past U+10FFFF are not characters.
    if (!valid || value < minimum || value > 0x10FFFF || (value >= 0xD800 && value <= 0xDFFF)) {
      out.push_back(kReplacement);
      i += static_cast<size_t>(consumed);
      continue;
    }
    out.push_back(value);
    i += static_cast<size_t>(length);
  }
  return out;
}

struct TextRenderer::Impl {
  FT_Library library = nullptr;
  std::array<FT_Face, 3> faces{};
  std::array<long, 3> face_size{};  // 26.6 size each face is currently set to
  std::unordered_map<std::uint64_t, Glyph> cache;

  explicit Impl(const FontFiles& files) {
    if (FT_Init_FreeType(&library) != 0) throw std::runtime_error("FreeType does not initialise");
    const std::array<const std::string*, 3> paths = {&files.regular, &files.bold, &files.mono};
    for (size_t i = 0; i < paths.size(); ++i) {
      const FT_Error error = FT_New_Face(library, paths[i]->c_str(), 0, &faces[i]);
      if (error != 0) {
        faces[i] = nullptr;
        release();
        throw std::runtime_error(*paths[i] + ": FreeType cannot load the font (error " +
                                 std::to_string(error) + ")");
      }
    }
  }

  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() { release(); }

  void release() {
    for (FT_Face& face : faces) {
      if (face != nullptr) FT_Done_Face(face);
      face = nullptr;
    }
    if (library != nullptr) FT_Done_FreeType(library);
    library = nullptr;
  }

  FT_Face face(FontFace which, long size) {
    const auto index = static_cast<size_t>(which);
    FT_Face f = faces[index];
    if (face_size[index] != size) {
      // 72 dpi makes one point one pixel, so the char size is the em size in pixels.
      if (FT_Set_Char_Size(f, 0, size, 72, 72) != 0) {
        throw std::runtime_error("FreeType cannot set a font size of " +
                                 std::to_string(size / 64.0) + " px");
      }
      face_size[index] = size;
    }
    return f;
  }

  const Glyph& glyph(FontFace which, long size, FT_UInt index) {
    const std::uint64_t key = (static_cast<std::uint64_t>(which) << 62) |
                              (static_cast<std::uint64_t>(size & 0x3FFFFFFF) << 32) | index;
    auto found = cache.find(key);
    if (found != cache.end()) return found->second;
    FT_Face f = face(which, size);
    // Light hinting snaps only vertically: crisp baselines, undistorted shapes and spacing.
    if (FT_Load_Glyph(f, index, FT_LOAD_TARGET_LIGHT) != 0 ||
        FT_Render_Glyph(f->glyph, FT_RENDER_MODE_NORMAL) != 0) {
      throw std::runtime_error("FreeType cannot render glyph " + std::to_string(index));
    }
    const FT_Bitmap& bitmap = f->glyph->bitmap;
    Glyph g;
    g.left = f->glyph->bitmap_left;
    g.top = f->glyph->bitmap_top;
    g.advance = f->glyph->advance.x;
    if (bitmap.rows > 0 && bitmap.width > 0) {
      const cv::Mat view(static_cast<int>(bitmap.rows), static_cast<int>(bitmap.width), CV_8UC1,
                         bitmap.buffer, static_cast<size_t>(std::abs(bitmap.pitch)));
      g.coverage = view.clone();
    }
    return cache.emplace(key, std::move(g)).first->second;
  }

  std::vector<Line> layout(std::string_view utf8, const TextStyle& style, long size) {
    // Bounded, so a process drawing at ever-new sizes does not grow without limit; cleared only
    // here, before any glyph of this layout is referenced.
    if (cache.size() > kMaxCachedGlyphs) cache.clear();
    FT_Face f = face(style.face, size);
    const bool kerning = FT_HAS_KERNING(f);
    std::vector<Line> lines(1);
    FT_UInt previous = 0;
    long pen = 0;
    for (char32_t c : decodeUtf8(utf8)) {
      if (c == U'\n') {
        lines.back().width = pen;
        lines.emplace_back();
        pen = 0;
        previous = 0;
        continue;
      }
      const FT_UInt index = FT_Get_Char_Index(f, c);
      if (kerning && previous != 0 && index != 0) {
        FT_Vector delta{};
        FT_Get_Kerning(f, previous, index, FT_KERNING_DEFAULT, &delta);
        pen += delta.x;
      }
      const Glyph& g = glyph(style.face, size, index);
      lines.back().glyphs.push_back({&g, pen});
      pen += g.advance;
      previous = index;
    }
    lines.back().width = pen;
    return lines;
  }

  TextExtent extentOf(const std::vector<Line>& lines, const TextStyle& style, long size) {
    FT_Face f = face(style.face, size);
    TextExtent extent;
    long widest = 0;
    for (const Line& line : lines) widest = std::max(widest, line.width);
    extent.width = ceilPixels(widest);
    extent.ascent = ceilPixels(f->size->metrics.ascender);
    extent.descent = ceilPixels(-f->size->metrics.descender);
    extent.line_advance = static_cast<int>(std::lround(style.line_spacing * size / 64.0));
    extent.lines = static_cast<int>(lines.size());
    return extent;
  }
};

TextRenderer::TextRenderer(const FontFiles& files) : impl_(std::make_unique<Impl>(files)) {}
TextRenderer::TextRenderer(TextRenderer&& other) noexcept = default;
TextRenderer& TextRenderer::operator=(TextRenderer&& other) noexcept = default;
TextRenderer::~TextRenderer() = default;

namespace {

long checkedSize(const TextStyle& style) {
  if (!(style.size_px > 0.0) || style.size_px > 4096.0) {
    throw std::invalid_argument("text: size must be in (0, 4096] pixels");
  }
  return toFixed(style.size_px);
}

}  // namespace

TextExtent TextRenderer::measure(std::string_view utf8, const TextStyle& style) {
  const long size = checkedSize(style);
  return impl_->extentOf(impl_->layout(utf8, style, size), style, size);
}

cv::Rect TextRenderer::draw(cv::Mat& image, std::string_view utf8, const cv::Point2d& anchor,
                            const TextStyle& style) {
  if (image.type() != CV_8UC3) throw std::invalid_argument("text: need a CV_8UC3 image");
  const long size = checkedSize(style);
  const std::vector<Line> lines = impl_->layout(utf8, style, size);
  const TextExtent extent = impl_->extentOf(lines, style, size);

  double first_baseline = anchor.y;
  switch (style.v_align) {
    case VAlign::kTop:
      first_baseline += extent.ascent;
      break;
    case VAlign::kMiddle:
      first_baseline += extent.ascent - 0.5 * extent.height();
      break;
    case VAlign::kBaseline:
      break;
    case VAlign::kBottom:
      first_baseline -= extent.height() - extent.ascent;
      break;
  }
  const int baseline0 = static_cast<int>(std::lround(first_baseline));
  // Colour in the image's BGR order, 0..255, for integer blending below.
  int bgr[3];
  for (int k = 0; k < 3; ++k) {
    bgr[2 - k] = static_cast<int>(std::lround(std::clamp(style.color[k], 0.0f, 1.0f) * 255.0f));
  }

  int left = std::numeric_limits<int>::max();
  for (size_t l = 0; l < lines.size(); ++l) {
    const Line& line = lines[l];
    double line_x = anchor.x;
    if (style.h_align == HAlign::kCenter) line_x -= 0.5 * line.width / 64.0;
    if (style.h_align == HAlign::kRight) line_x -= line.width / 64.0;
    const long origin_x = toFixed(line_x);
    left = std::min(left, floorPixels(origin_x));
    const int baseline = baseline0 + static_cast<int>(l) * extent.line_advance;
    for (const PlacedGlyph& placed : line.glyphs) {
      const Glyph& g = *placed.glyph;
      if (g.coverage.empty()) continue;
      const int x0 = roundPixels(origin_x + placed.pen_x) + g.left;
      const int y0 = baseline - g.top;
      for (int r = std::max(0, -y0); r < g.coverage.rows && y0 + r < image.rows; ++r) {
        const unsigned char* coverage = g.coverage.ptr<unsigned char>(r);
        auto* row = image.ptr<unsigned char>(y0 + r);
        for (int c = std::max(0, -x0); c < g.coverage.cols && x0 + c < image.cols; ++c) {
          const int a = coverage[c];
          if (a == 0) continue;
          unsigned char* pixel = row + 3 * (x0 + c);
          for (int k = 0; k < 3; ++k) {
            pixel[k] = static_cast<unsigned char>((pixel[k] * (255 - a) + bgr[k] * a + 127) / 255);
          }
        }
      }
    }
  }
  return {left, baseline0 - extent.ascent, extent.width, extent.height()};
}

bool TextRenderer::hasGlyph(char32_t codepoint, FontFace face) {
  return FT_Get_Char_Index(impl_->faces[static_cast<size_t>(face)], codepoint) != 0;
}

}  // namespace dk::render
