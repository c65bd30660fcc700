#include "core/grasp/grasp_search.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <queue>

namespace dk {

bool ranksBefore(const Grasp& a, const Grasp& b) {
  if (a.quality.quality != b.quality.quality) return a.quality.quality > b.quality.quality;
  return a.p != b.p ? a.p < b.p : a.q < b.q;
}

namespace {

// The best `capacity` grasps seen so far, best first.
class RankedList {
 public:
  explicit RankedList(int capacity) : capacity_(capacity) {}

  bool full() const { return static_cast<int>(items_.size()) >= capacity_; }
  /// The quality a newcomer must reach (ties then go by node order); 0 while not full.
  double threshold() const { return full() ? items_.back().quality.quality : 0.0; }
  bool wouldAccept(const Grasp& g) const {
    if (capacity_ <= 0 || !(g.quality.quality > 0.0)) return false;
    return !full() || ranksBefore(g, items_.back());
  }
  void insert(Grasp g) {
    items_.insert(std::upper_bound(items_.begin(), items_.end(), g, ranksBefore), std::move(g));
    if (static_cast<int>(items_.size()) > capacity_) items_.pop_back();
  }
  std::vector<Grasp>& items() { return items_; }

 private:
  int capacity_;
  std::vector<Grasp> items_;
};

// Offers the pair to a list: evaluates nothing, filters only what could enter.
void offer(RankedList& list, const Grasp& g, const PairFilter& filter) {
  if (list.wouldAccept(g) && (!filter || filter(g.p, g.q))) list.insert(g);
}

Grasp makeGrasp(const GraspField& field, int i, int j, const QualityOptions& quality) {
  Grasp g;
  g.p = std::min(i, j);
  g.q = std::max(i, j);
  g.quality = evaluatePair(field, g.p, g.q, quality);
  return g;
}

// A ball of nodes of one kernel with what bounds F on it: its bounding sphere, the cone of
// its normals and the largest per-node bound B.
struct Cluster {
  Eigen::Vector3d centre;
  double radius = 0;
  Eigen::Vector3d axis;
  double cone = 0;  // half-angle, radians
  double max_bound = 0;
  int begin = 0, end = 0;  // range in KernelTree::nodes
  int left = -1, right = -1;
  bool leaf() const { return left < 0; }
};

struct KernelTree {
  std::vector<int> nodes;
  std::vector<double> bound;      // B per entry of nodes
  std::vector<Cluster> clusters;  // clusters[0] is the root
};

double angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

int buildCluster(KernelTree& t, const GraspField& f, int begin, int end, int leaf_size) {
  Cluster c;
  c.begin = begin;
  c.end = end;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo, sum = Eigen::Vector3d::Zero();
  for (int k = begin; k < end; ++k) {
    const Eigen::Vector3d p = f.positions.row(t.nodes[k]);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    sum += f.normals.row(t.nodes[k]).transpose();
    c.max_bound = std::max(c.max_bound, t.bound[k]);
  }
  c.centre = 0.5 * (lo + hi);
  c.axis = sum.norm() > 1e-12 ? Eigen::Vector3d(sum.normalized()) : Eigen::Vector3d::UnitZ();
  for (int k = begin; k < end; ++k) {
    c.radius = std::max(c.radius, (f.positions.row(t.nodes[k]).transpose() - c.centre).norm());
    c.cone = std::max(c.cone, angle(c.axis, f.normals.row(t.nodes[k]).transpose()));
  }
  if (sum.norm() <= 1e-12) c.cone = std::numbers::pi;
  const int index = static_cast<int>(t.clusters.size());
  t.clusters.push_back(c);
  if (end - begin <= leaf_size) return index;

  // Median split along the longest side; ties by node index keep the tree deterministic.
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  std::vector<std::pair<int, double>> order;
  for (int k = begin; k < end; ++k) order.emplace_back(t.nodes[k], t.bound[k]);
  std::nth_element(order.begin(), order.begin() + (mid - begin), order.end(),
                   [&](const auto& a, const auto& b) {
                     const double xa = f.positions(a.first, axis), xb = f.positions(b.first, axis);
                     return xa != xb ? xa < xb : a.first < b.first;
                   });
  for (int k = begin; k < end; ++k) {
    t.nodes[k] = order[k - begin].first;
    t.bound[k] = order[k - begin].second;
  }
  const int left = buildCluster(t, f, begin, mid, leaf_size);
  const int right = buildCluster(t, f, mid, end, leaf_size);
  t.clusters[index].left = left;
  t.clusters[index].right = right;
  return index;
}

// A lower bound of λ, the distance from O to the line PQ, over P in ball A and Q in ball B
// (dist > reach): for any point X of the line, λ = |X| sin ∠(X, d); take X = P, with |P| at least
// |c_A| − r_A, ∠(P, c_A) at most asin(r_A / |c_A|), and d within `spread` of the direction e
// between the centres; sin is concave on [0, π], so its least is at an end of that range.
double lambdaLowerBound(const Cluster& A, const Eigen::Vector3d& e, double spread) {
  const double reach = A.centre.norm();
  if (!(reach > A.radius)) return 0.0;
  const double tilt = std::asin(A.radius / reach) + spread;
  const double middle = angle(A.centre, e);
  const double lo = std::max(0.0, middle - tilt), hi = std::min(std::numbers::pi, middle + tilt);
  return (reach - A.radius) * std::min(std::sin(lo), std::sin(hi));
}

// An upper bound of F over all pairs (P in A, Q in B), from the necessary conditions of each
// factor: τ through the normal cones, the width, Fα through the directions between the two
// balls, Fλ through the lines between them, and Fχ·Fρ through the per-node bounds. 0 when no
// pair can have F > 0.
class PairBound {
 public:
  PairBound(const QualityOptions& q, const SearchOptions& s)
      : q_(q), s_(s), theta_(frictionHalfAngle(q)) {}

  double operator()(const Cluster& A, const Cluster& B) const {
    double bound = std::min(A.max_bound, B.max_bound);
    if (!(bound > 0.0)) return 0.0;
    const Eigen::Vector3d between = B.centre - A.centre;
    const double dist = between.norm();
    const double reach = A.radius + B.radius;
    if (dist - reach > s_.max_width) return 0.0;
    constexpr double kSlack = 1e-9;  // radians: covers the rounding of the angles below
    if (!q_.strict_antipodal && angle(A.axis, -B.axis) - A.cone - B.cone > 2.0 * theta_ + kSlack)
      return 0.0;
    double alpha = 0.0, lambda = 0.0;
    if (dist > reach) {
      const Eigen::Vector3d e = between / dist;
      const double spread = std::asin(std::min(1.0, reach / dist));
      const double alpha_p = angle(-A.axis, e) - A.cone - spread;
      const double alpha_q = angle(B.axis, e) - B.cone - spread;
      alpha = std::max(0.0, std::max(alpha_p, alpha_q) - kSlack);
      lambda = std::max(
          0.0, std::max(lambdaLowerBound(A, e, spread), lambdaLowerBound(B, e, spread)) - kSlack);
    }
    if (q_.strict_antipodal && alpha > theta_) return 0.0;
    bound *= std::exp(-q_.a * alpha);
    bound *=
        q_.lambda_exponential ? std::exp(-lambda * lambda) : std::max(0.0, 1.0 - lambda * lambda);
    if (!(bound > 0.0)) return 0.0;
    return bound * (1.0 + 1e-9) + 1e-15;  // never below F's own rounding
  }

 private:
  const QualityOptions& q_;
  const SearchOptions& s_;
  double theta_;
};

struct Work {
  double bound;
  int ka, kb, ca, cb;
  bool operator<(const Work& o) const {  // max-heap on bound, then a fixed order
    if (bound != o.bound) return bound < o.bound;
    if (ka != o.ka) return ka > o.ka;
    if (kb != o.kb) return kb > o.kb;
    if (ca != o.ca) return ca > o.ca;
    return cb > o.cb;
  }
};

class BranchAndBound {
 public:
  BranchAndBound(const GraspField& f, const QualityOptions& q, const SearchOptions& s,
                 const PairFilter& filter, const std::vector<KernelTree>& trees,
                 SearchResult& stats)
      : f_(f), q_(q), s_(s), filter_(filter), trees_(trees), bound_(q, s), stats_(stats) {}

  // Fills `list` with the best pairs between the kernel pairs given.
  void run(const std::vector<std::pair<int, int>>& kernel_pairs, RankedList& list) {
    std::priority_queue<Work> queue;
    auto push = [&](int ka, int kb, int ca, int cb) {
      const double b = bound_(trees_[ka].clusters[ca], trees_[kb].clusters[cb]);
      ++stats_.cluster_pairs;
      if (b > 0.0 && !(list.full() && b < list.threshold())) queue.push({b, ka, kb, ca, cb});
    };
    for (auto [ka, kb] : kernel_pairs)
      if (!trees_[ka].clusters.empty() && !trees_[kb].clusters.empty()) push(ka, kb, 0, 0);
    while (!queue.empty()) {
      const Work w = queue.top();
      queue.pop();
      if (list.full() && w.bound < list.threshold()) break;  // nothing left can enter
      const Cluster& A = trees_[w.ka].clusters[w.ca];
      const Cluster& B = trees_[w.kb].clusters[w.cb];
      if (A.leaf() && B.leaf()) {
        evaluateLeaves(w.ka, A, w.kb, B, list);
      } else if (!A.leaf() && (B.leaf() || A.radius >= B.radius)) {
        push(w.ka, w.kb, A.left, w.cb);
        push(w.ka, w.kb, A.right, w.cb);
      } else {
        push(w.ka, w.kb, w.ca, B.left);
        push(w.ka, w.kb, w.ca, B.right);
      }
    }
  }

 private:
  void evaluateLeaves(int ka, const Cluster& A, int kb, const Cluster& B, RankedList& list) {
    const KernelTree& ta = trees_[ka];
    const KernelTree& tb = trees_[kb];
    for (int i = A.begin; i < A.end; ++i)
      for (int j = B.begin; j < B.end; ++j) {
        ++stats_.pairs_tested;
        // F <= min(B(P), B(Q)): a pair below the list's threshold cannot enter.
        const double node_bound = std::min(ta.bound[i], tb.bound[j]) * (1.0 + 1e-9) + 1e-15;
        if (list.full() && node_bound < list.threshold()) continue;
        const int p = ta.nodes[i], q = tb.nodes[j];
        if ((f_.positions.row(p) - f_.positions.row(q)).norm() > s_.max_width) continue;
        ++stats_.pairs_evaluated;
        offer(list, makeGrasp(f_, p, q, q_), filter_);
      }
  }

  const GraspField& f_;
  const QualityOptions& q_;
  const SearchOptions& s_;
  const PairFilter& filter_;
  const std::vector<KernelTree>& trees_;
  PairBound bound_;
  SearchResult& stats_;
};

// Every pair of kernels (a < b), strongest first: descending m(a) + m(b), ties in (a, b) order.
std::vector<std::pair<int, int>> kernelPairsStrongestFirst(const GraspField& f, int kernels) {
  std::vector<std::pair<int, int>> all;
  for (int a = 0; a < kernels; ++a)
    for (int b = a + 1; b < kernels; ++b) all.emplace_back(a, b);
  auto votes = [&](int k) {
    return static_cast<size_t>(k) < f.kernel_votes.size() ? f.kernel_votes[k] : 0.0;
  };
  std::stable_sort(all.begin(), all.end(), [&](const auto& x, const auto& y) {
    return votes(x.first) + votes(x.second) > votes(y.first) + votes(y.second);
  });
  return all;
}

// Strategy 2's answer from the kernel pairs strongest first: the first `limit` that hold a
// grasp (all when limit is 0), then back in (a, b) order.
void keepStrongest(std::vector<KernelPairGrasps>& found, int limit) {
  if (limit > 0 && found.size() > static_cast<size_t>(limit)) found.resize(limit);
  std::sort(found.begin(), found.end(),
            [](const auto& x, const auto& y) { return std::pair(x.a, x.b) < std::pair(y.a, y.b); });
}

SearchResult bruteForce(const GraspField& f, const QualityOptions& q, const SearchOptions& s,
                        const PairFilter& filter) {
  SearchResult r;
  r.exhaustive = true;
  const int n = static_cast<int>(f.positions.rows());
  RankedList top(s.top_k);
  std::map<std::pair<int, int>, RankedList> per_pair;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      ++r.pairs_tested;
      ++r.pairs_evaluated;
      const Grasp g = makeGrasp(f, i, j, q);
      if (!(g.quality.quality > 0.0)) continue;
      if ((f.positions.row(i) - f.positions.row(j)).norm() > s.max_width) continue;
      offer(top, g, filter);
      const auto key = std::minmax(f.kernel[i], f.kernel[j]);
      offer(per_pair.try_emplace({key.first, key.second}, s.per_kernel_pair).first->second, g,
            filter);
    }
  r.top = std::move(top.items());
  int kernels = 0;
  for (int k : f.kernel) kernels = std::max(kernels, k + 1);
  for (auto [a, b] : kernelPairsStrongestFirst(f, kernels)) {
    ++r.kernel_pairs_searched;
    const auto found = per_pair.find({a, b});
    if (found != per_pair.end() && !found->second.items().empty())
      r.kernel_pairs.push_back({a, b, found->second.items()});
    if (s.kernel_pairs > 0 && r.kernel_pairs.size() == static_cast<size_t>(s.kernel_pairs)) break;
  }
  keepStrongest(r.kernel_pairs, s.kernel_pairs);
  return r;
}

}  // namespace

SearchResult searchGrasps(const GraspField& f, const QualityOptions& q, const SearchOptions& s,
                          const PairFilter& filter) {
  const long long n = f.positions.rows();
  SearchResult r;
  if (s.exhaustive) {
    r = bruteForce(f, q, s, filter);
  } else {
    int kernels = 0;
    for (int k : f.kernel) kernels = std::max(kernels, k + 1);
    std::vector<KernelTree> trees(kernels);
    for (int i = 0; i < static_cast<int>(n); ++i) {
      const double b = nodeQualityBound(f, i, q);
      if (b > 0.0) {  // nodes that cannot reach F > 0 never enter a tree
        trees[f.kernel[i]].nodes.push_back(i);
        trees[f.kernel[i]].bound.push_back(b);
      }
    }
    for (KernelTree& t : trees)
      if (!t.nodes.empty()) buildCluster(t, f, 0, static_cast<int>(t.nodes.size()), s.leaf_size);

    BranchAndBound search(f, q, s, filter, trees, r);
    const std::vector<std::pair<int, int>> all = kernelPairsStrongestFirst(f, kernels);
    RankedList top(s.top_k);
    search.run(all, top);
    r.top = std::move(top.items());
    for (auto [a, b] : all) {
      ++r.kernel_pairs_searched;
      RankedList list(s.per_kernel_pair);
      search.run({{a, b}}, list);
      if (!list.items().empty()) r.kernel_pairs.push_back({a, b, std::move(list.items())});
      if (s.kernel_pairs > 0 && r.kernel_pairs.size() == static_cast<size_t>(s.kernel_pairs)) break;
    }
    keepStrongest(r.kernel_pairs, s.kernel_pairs);
  }
  r.pairs_total = n * (n - 1) / 2;
  return r;
}

}  // namespace dk
