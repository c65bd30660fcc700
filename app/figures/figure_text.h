// Numbers and names as the figures print them: a true minus sign, degrees, percentages,
// subscripts, kernel names and the grasp's feature and factor lines.
#pragma once

#include <string>

#include "core/grasp/closest_rejected_pair.h"
#include "core/grasp/grasp_search.h"
#include "core/grasp/pair_features.h"

namespace dk {

struct Analysis;

/// The note of a panel whose subject needs a grasp when there is none: "no grasp: " and the
/// cause the pair counts name (search.rejected_by).
std::string noGraspNote(const Analysis& analysis);

/// The quality F as the figures print it: 3 decimals (`decimals`) from 0.01 up, below that 3
/// significant digits, so that a tiny F never reads "0.000"; exactly 0 prints "0".
std::string qualityText(double quality, int decimals = 3);

/// The factors of F (eq. 12) that are 0, as "Fρ" or "Fτ and Fρ"; empty if none is.
std::string zeroFactorsText(const PairFactors& factors);

/// A sentence on the pair nearest to a grasp when there is none: "closest pair: P node 12 (k3),
/// Q node 40 (k5); F = 0 by Fρ = 0 (ρ = 0); its other factors give 0.41", or what rejected a
/// pair with F > 0 (the opening, the gripper).
std::string rejectedPairNote(const Analysis& analysis, const RejectedPair& closest);

/// `s` with a leading '-' replaced by a true minus sign (U+2212).
std::string withTrueMinus(std::string s);

/// `value` with `digits` significant digits (as %.*g), true minus sign.
std::string significantText(double value, int digits = 3);

/// `value` with `decimals` digits after the point (as %.*f), true minus sign.
std::string fixedText(double value, int decimals);

/// An angle given in radians, printed in degrees with one decimal and a degree sign.
std::string degreesText(double radians);

/// A percentage with one decimal and a percent sign.
std::string percentText(double percent);

/// n >= 0 in Unicode subscript digits, for captions (WF₃, CC₂).
std::string subscript(int n);

/// A kernel's name: "k3" for id 3, "none" for a negative id (a node in no kernel).
std::string kernelName(int kernel);

/// The last component of `path` ("bunny.obj"), for titles.
std::string fileName(const std::string& path);

/// The six features of a pair: τ, σ, α (degrees), λ, χ, ρ.
std::string featureLine(const PairFeatures& features);

/// The quality F and its six factors: "F = ... = Fτ ... · Fσ ... · ...".
std::string factorLine(const PairQuality& quality);

}  // namespace dk
