#include "app/figures/figure_text.h"

#include <cmath>
#include <filesystem>
#include <utility>
#include <vector>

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

std::string qualityText(double quality, int decimals) {
  if (quality == 0) return "0";
  return std::abs(quality) >= 0.01 ? fixedText(quality, decimals) : significantText(quality, 3);
}

std::string zeroFactorsText(const PairFactors& f) {
  std::vector<std::string> zero;
  const std::pair<double, const char*> factors[] = {{f.tau, "F\u03c4"},   {f.sigma, "F\u03c3"},
                                                    {f.alpha, "F\u03b1"}, {f.lambda, "F\u03bb"},
                                                    {f.chi, "F\u03c7"},   {f.rho, "F\u03c1"}};
  for (const auto& [value, name] : factors)
    if (!(value > 0)) zero.push_back(name);
  std::string text;
  for (size_t i = 0; i < zero.size(); ++i)
    text += (i == 0 ? "" : i + 1 == zero.size() ? " and " : ", ") + zero[i];
  return text;
}

std::string rejectedPairNote(const Analysis& a, const RejectedPair& closest) {
  const Grasp& g = closest.pair;
  const auto& kernel = a.grasps.snr.node_kernel;
  const std::string pair = "closest pair: P node " + std::to_string(g.p) + " (" +
                           kernelName(kernel[static_cast<size_t>(g.p)]) + "), Q node " +
                           std::to_string(g.q) + " (" +
                           kernelName(kernel[static_cast<size_t>(g.q)]) + "); ";
  if (closest.by == RejectedBy::kWidth) {
    const double width =
        (a.grasps.field.positions.row(g.p) - a.grasps.field.positions.row(g.q)).norm();
    return pair + "F = " + qualityText(g.quality.quality) +
           ", but |PQ| = " + significantText(a.normalization.lengthToInput(width), 4) +
           " is wider than the opening (" +
           significantText(a.normalization.lengthToInput(a.grasp_options.search.max_width), 4) +
           ", input units)";
  }
  if (closest.by == RejectedBy::kGripper)
    return pair + "F = " + qualityText(g.quality.quality) +
           ", but the gripper check found no free approach";
  const PairFeatures& x = g.quality.features;
  std::string why = zeroFactorsText(g.quality.factors);
  if (!(g.quality.factors.rho > 0)) why += " (\u03c1 = " + significantText(x.rho) + ")";
  if (!(g.quality.factors.tau > 0)) why += " (normals not opposed within the friction cone)";
  if (!(g.quality.factors.lambda > 0)) why += " (\u03bb = " + fixedText(x.lambda, 3) + ")";
  return pair + "F = 0 by " + why + "; its other factors give " +
         qualityText(closest.nonzero_product);
}

std::string factorLine(const PairQuality& q) {
  const PairFactors& f = q.factors;
  return "F = " + qualityText(q.quality, 4) + " = F\u03c4 " + significantText(f.tau) +
         " \u00b7 F\u03c3 " + significantText(f.sigma) + " \u00b7 F\u03b1 " +
         fixedText(f.alpha, 3) + " \u00b7 F\u03bb " + fixedText(f.lambda, 3) + " \u00b7 F\u03c7 " +
         fixedText(f.chi, 3) + " \u00b7 F\u03c1 " + fixedText(f.rho, 3);
}

}  // namespace dk
