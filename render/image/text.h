// UTF-8 text drawn onto images with FreeType: anti-aliased, real Unicode, sizes in pixels.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>
#include <string>
#include <string_view>

namespace dk::render {

/// Which of the three faces to draw with.
enum class FontFace {
  kRegular,  ///< DejaVu Sans
  kBold,     ///< DejaVu Sans Bold
  kMono,     ///< DejaVu Sans Mono (tables of numbers)
};

/// Horizontal placement of text relative to its anchor.
enum class HAlign { kLeft, kCenter, kRight };
/// Vertical placement of text relative to its anchor.
enum class VAlign {
  kTop,       ///< anchor on the top of the first line (its ascender)
  kMiddle,    ///< anchor halfway between the first line's ascender and the last one's descender
  kBaseline,  ///< anchor on the first line's baseline
  kBottom,    ///< anchor on the last line's descender
};

/// How a string is drawn.
struct TextStyle {
  double size_px = 16.0;                    ///< em size in pixels
  FontFace face = FontFace::kRegular;       ///< typeface
  Eigen::Vector3f color{0.0f, 0.0f, 0.0f};  ///< RGB in [0, 1]
  HAlign h_align = HAlign::kLeft;           ///< horizontal placement of the anchor
  VAlign v_align = VAlign::kBaseline;       ///< vertical placement of the anchor
  double line_spacing = 1.2;                ///< baseline-to-baseline distance, in ems
};

/// The size of laid-out text, pixels. Lines are split at '\n'.
struct TextExtent {
  int width = 0;        ///< advance width of the widest line
  int ascent = 0;       ///< first baseline to the top of the face's ascender (> 0)
  int descent = 0;      ///< last baseline to the bottom of the face's descender (> 0)
  int line_advance = 0;  ///< baseline-to-baseline distance
  int lines = 0;        ///< number of lines
  /// Total height from the first ascender to the last descender.
  int height() const { return ascent + (lines > 1 ? (lines - 1) * line_advance : 0) + descent; }
};

/// Where the three font files live.
struct FontFiles {
  std::string regular = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";    ///< kRegular
  std::string bold = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";  ///< kBold
  std::string mono = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";   ///< kMono
};

/// Draws and measures text. Owns the FreeType library, its faces and a glyph cache, so make one
/// and reuse it. Not thread-safe: one per thread.
class TextRenderer {
 public:
  /// Opens the three faces; throws std::runtime_error naming a file FreeType cannot load.
  explicit TextRenderer(const FontFiles& files = {});
  TextRenderer(TextRenderer&& other) noexcept;
  TextRenderer& operator=(TextRenderer&& other) noexcept;
  TextRenderer(const TextRenderer&) = delete;
  TextRenderer& operator=(const TextRenderer&) = delete;
  ~TextRenderer();

  /// Size of `utf8` laid out in `style` (alignment ignored). Invalid UTF-8 becomes U+FFFD.
  TextExtent measure(std::string_view utf8, const TextStyle& style);

  /// Draws `utf8` onto a CV_8UC3 (BGR) image, anchored at `anchor` (pixels, x right, y down)
  /// as `style` aligns it, blending glyph coverage for anti-aliasing; clips at the borders.
  /// Returns the rectangle the laid-out text occupies (may extend past the image). Throws
  /// std::invalid_argument for another image type.
  cv::Rect draw(cv::Mat& image, std::string_view utf8, const cv::Point2d& anchor,
                const TextStyle& style);

  /// True if `face` has a real glyph (not the missing-glyph box) for `codepoint`.
  bool hasGlyph(char32_t codepoint, FontFace face);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Decodes UTF-8 into code points; each invalid or truncated sequence becomes U+FFFD.
std::u32string decodeUtf8(std::string_view utf8);

}  // namespace dk::render
