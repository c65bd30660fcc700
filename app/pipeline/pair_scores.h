// Scores for contact pairs found elsewhere: the paper's features and F at the nearest TR
// nodes, and the Ferrari–Canny ε at the given points on the input surface. With --rho surface
// the pair's ρ is ρ_s at the given points, referred to S's own normal there (an external
// contact has no kernel); the other features stay the nearest nodes'. The search's checks all
// apply: those of F at the nodes, the opening and the finger boxes at the given contacts.
#pragma once

#include <string>
#include <vector>

#include "app/pipeline/analysis.h"
#include "app/pipeline/contact_pair.h"

namespace dk {

/// What `score` says of one pair. Unit frame unless named.
struct PairScore {
  ContactPair pair;                                 ///< as given, input frame
  int node_p = 0, node_q = 0;                       ///< the TR nodes nearest to p and to q
  double node_distance_p = 0, node_distance_q = 0;  ///< |p - node_p|, |q - node_q|
  PairQuality quality;  ///< features, factors and F of (node_p, node_q); ρ as the header says
  Contact contact_p, contact_q;  ///< the fingers on the input surface, where ε puts them
  double epsilon = 0;            ///< Ferrari–Canny ε of the fingers at p and q
  /// The search's first check that rules the pair out (pairRejection's names, or "fingers");
  /// empty when none does. A rejected pair has F = 0, its features and factors as measured.
  std::string rejected;
};

/// Scores every pair on the analysed object (its TR, kernels and input surface). Pairs are
/// independent and scored in parallel; the result does not depend on the thread count.
std::vector<PairScore> scoreContactPairs(const Analysis& analysis,
                                         const std::vector<ContactPair>& pairs);

}  // namespace dk
