#include "app/figures/figure_text.h"

#include <filesystem>

#include "app/pipeline/analysis.h"
#include "core/util/number_text.h"

namespace dk {

std::string noGraspNote(const Analysis& a) {
  const GraspOptions& g = a.grasp_options;
  return "no grasp: " + emptyListCause(a.grasps.rejections, g.contact.rho == RhoSource::kWaveFronts,
                                       g.gripper.width > 0);
}

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

std::string withTrueMinus(std::string s) {
  if (!s.empty() && s[0] == '-') s.replace(0, 1, "\u2212");
  return s;
}

std::string significantText(double value, int digits) {
  return withTrueMinus(significantDigits(value, digits));
}

std::string fixedText(double value, int decimals) {
  return withTrueMinus(fixedDigits(value, decimals));
}

std::string degreesText(double radians) { return fixedText(radians * 180.0 / kPi, 1) + "\u00b0"; }

std::string percentText(double percent) { return fixedText(percent, 1) + "%"; }

std::string subscript(int n) {
  static const char* const kDigits[] = {"\u2080", "\u2081", "\u2082", "\u2083", "\u2084",
                                        "\u2085", "\u2086", "\u2087", "\u2088", "\u2089"};
  std::string s;
  for (char c : std::to_string(n)) s += kDigits[c - '0'];
  return s;
}

// std::string("k"): GCC 12 at -O3 warns (falsely) of an overflow in "k" + std::string.
std::string kernelName(int kernel) {
  return kernel >= 0 ? std::string("k") + std::to_string(kernel) : "none";
}

std::string fileName(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

std::string featureLine(const PairFeatures& f) {
  return "\u03c4 = " + significantText(f.tau) + "   \u03c3 = " + significantText(f.sigma) +
         "   \u03b1 = " + degreesText(f.alpha) + "   \u03bb = " + fixedText(f.lambda, 3) +
         "   \u03c7 = " + fixedText(f.chi, 3) + "   \u03c1 = " + fixedText(f.rho, 3);
}

std::string factorLine(const PairQuality& q) {
  const PairFactors& f = q.factors;
  return "F = " + fixedText(q.quality, 4) + " = F\u03c4 " + significantText(f.tau) +
         " \u00b7 F\u03c3 " + significantText(f.sigma) + " \u00b7 F\u03b1 " +
         fixedText(f.alpha, 3) + " \u00b7 F\u03bb " + fixedText(f.lambda, 3) + " \u00b7 F\u03c7 " +
         fixedText(f.chi, 3) + " \u00b7 F\u03c1 " + fixedText(f.rho, 3);
}

}  // namespace dk
