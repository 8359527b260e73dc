#include "ompl_deform/gp/NeighbourIndex.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "ompl_deform/gp/FastMath.h"
#include "ompl_deform/gp/GpError.h"

namespace ompl_deform::gp {
namespace {

/* Points per leaf at most. Leaves are scanned with a loop over their points that vectorises,
   so larger leaves than nanoflann's (10) pay: fewer nodes, same exact result. */
constexpr int kLeafSize = 32;

/* The k nearest so far as a bounded max-heap on (squared distance, index), so that ties rank
   by index as in bruteForce(). Comparisons are branch-free (& and |, and the larger child is
   picked arithmetically): the outcomes are random, and mispredicted branches made the heap
   the larger half of the search. */
class Heap {
 public:
  static constexpr int kMaxSorted = 256;
  Heap(int k, int* indices, double* d2) : k_(k), idx_(indices), d2_(d2) {}
  /* Whether (d, i) would enter the k nearest. */
  bool accepts(double d, int i) const { return n_ < k_ || less(d, i, d2_[0], idx_[0]); }
  /* Largest squared distance a point may have and still enter (infinity until k are held). */
  double bound() const { return n_ < k_ ? std::numeric_limits<double>::infinity() : d2_[0]; }
  void add(double d, int i) {  // requires accepts(d, i)
    if (n_ < k_)
      siftUp(n_++, d, i);
    else
      siftDown(d, i);
  }
  /* Sort the held points nearest first; returns their number. Each point's rank is the
     number of points before it, counted without branches (faster than a heap sort's
     unpredictable sift-downs for k ~ 50). */
  int finish() {
    if (n_ > kMaxSorted) {  // heap sort in place
      const int n = n_;
      for (int m = n - 1; m > 0; --m) {
        const double d = d2_[m];
        const int i = idx_[m];
        d2_[m] = d2_[0];
        idx_[m] = idx_[0];
        n_ = m;
        siftDown(d, i);
      }
      return n_ = n;
    }
    double d[kMaxSorted];
    int idx[kMaxSorted];
    std::copy(d2_, d2_ + n_, d);
    std::copy(idx_, idx_ + n_, idx);
    for (int a = 0; a < n_; ++a) {
      int rank = 0;
      for (int b = 0; b < n_; ++b) rank += less(d[b], idx[b], d[a], idx[a]);
      d2_[rank] = d[a];
      idx_[rank] = idx[a];
    }
    return n_;
  }

 private:
  static bool less(double da, int ia, double db, int ib) {
    return (da < db) | ((da == db) & (ia < ib));
  }
  void siftUp(int pos, double d, int i) {
    while (pos > 0) {
      const int parent = (pos - 1) / 2;
      if (!less(d2_[parent], idx_[parent], d, i)) break;
      d2_[pos] = d2_[parent];
      idx_[pos] = idx_[parent];
      pos = parent;
    }
    d2_[pos] = d;
    idx_[pos] = i;
  }
  /* Replace the root by (d, i) and restore the heap over the first n_ entries. */
  void siftDown(double d, int i) {
    int pos = 0;
    for (;;) {
      int c = 2 * pos + 1;
      if (c >= n_) break;
      if (c + 1 < n_) c += less(d2_[c], idx_[c], d2_[c + 1], idx_[c + 1]);
      if (!less(d, i, d2_[c], idx_[c])) break;
      d2_[pos] = d2_[c];
      idx_[pos] = idx_[c];
      pos = c;
    }
    d2_[pos] = d;
    idx_[pos] = i;
  }
  int k_, n_ = 0;
  int* idx_;
  double* d2_;
};

}  // namespace

/* A k-d tree with buckets of up to kLeafSize points (median splits on the widest dimension,
   bounds as in nanoflann: the search adds the squared gap to a cell only in the dimension
   that was cut). Hand-written rather than nanoflann because nanoflann reads each point
   through an index and evaluates one distance at a time; here each leaf's points lie
   contiguously per coordinate (SoA), so a leaf's distances are one vector loop. The sum over
   coordinates runs in the same order as bruteForce(), so distances agree to the bit. */
struct NeighbourIndex::Tree {
  struct Node {
    int begin, end;                // positions of the node's points
    int child1 = -1, child2 = -1;  // child1: coordinate <= divLow, child2: >= divHigh
    int dim = 0;
    double divLow = 0, divHigh = 0;
  };
  int d = 0, n = 0;
  std::vector<Node> nodes;
  std::vector<int> original;   // position -> row of the point matrix
  std::vector<double> soa;     // coordinate j of position p at soa[j * n + p]
  std::vector<double> lo, hi;  // bounding box of all points

  explicit Tree(const RowMatrix& pts)
      : d(static_cast<int>(pts.cols())), n(static_cast<int>(pts.rows())) {
    original.resize(n);
    std::iota(original.begin(), original.end(), 0);
    lo.assign(d, std::numeric_limits<double>::infinity());
    hi.assign(d, -std::numeric_limits<double>::infinity());
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < d; ++j) {
        lo[j] = std::min(lo[j], pts(i, j));
        hi[j] = std::max(hi[j], pts(i, j));
      }
    nodes.reserve(2 * (n / kLeafSize + 1));
    build(pts, 0, n);
    soa.resize(static_cast<size_t>(d) * n);
    for (int p = 0; p < n; ++p)
      for (int j = 0; j < d; ++j) soa[static_cast<size_t>(j) * n + p] = pts(original[p], j);
  }

  int build(const RowMatrix& pts, int begin, int end) {
    const int id = static_cast<int>(nodes.size());
    nodes.push_back(Node{begin, end});
    if (end - begin <= kLeafSize) return id;
    int dim = 0;
    double widest = -1;
    for (int j = 0; j < d; ++j) {
      double a = std::numeric_limits<double>::infinity(), b = -a;
      for (int p = begin; p < end; ++p) {
        a = std::min(a, pts(original[p], j));
        b = std::max(b, pts(original[p], j));
      }
      if (b - a > widest) widest = b - a, dim = j;
    }
    const int mid = begin + (end - begin) / 2;
    std::nth_element(original.begin() + begin, original.begin() + mid, original.begin() + end,
                     [&](int a, int b) { return pts(a, dim) < pts(b, dim); });
    double divLow = -std::numeric_limits<double>::infinity();
    for (int p = begin; p < mid; ++p) divLow = std::max(divLow, pts(original[p], dim));
    double divHigh = std::numeric_limits<double>::infinity();
    for (int p = mid; p < end; ++p) divHigh = std::min(divHigh, pts(original[p], dim));
    const int c1 = build(pts, begin, mid);
    const int c2 = build(pts, mid, end);
    Node& node = nodes[id];
    node.child1 = c1;
    node.child2 = c2;
    node.dim = dim;
    node.divLow = divLow;
    node.divHigh = divHigh;
    return id;
  }

  /* Offer the points of leaf \p node to \p heap. */
  template <int Dim>
  void scanLeaf(const Node& node, const double* q, Heap& heap) const {
    const int dd = Dim > 0 ? Dim : d, len = node.end - node.begin;
    double dist[kLeafSize];
    for (int i = 0; i < len; ++i) dist[i] = 0.0;
    for (int j = 0; j < dd; ++j) {
      const double* c = soa.data() + static_cast<size_t>(j) * n + node.begin;
      const double qj = q[j];
      for (int i = 0; i < len; ++i) {
        const double t = c[i] - qj;
        dist[i] += t * t;
      }
    }
    // Most points are farther than the current bound: list the others without branches,
    // then offer only those to the heap.
    const double bound = heap.bound();
    int near[kLeafSize], m = 0;
    for (int i = 0; i < len; ++i) {
      near[m] = i;
      m += dist[i] <= bound;
    }
    for (int t = 0; t < m; ++t) {
      const int i = near[t], row = original[node.begin + i];
      if (heap.accepts(dist[i], row)) heap.add(dist[i], row);
    }
  }

  /* Depth-first search, nearer child first, with an explicit stack, so that the whole search
     is one function, compiled once per clone (without FMA, so that distances round as in
     bruteForce()). Each pending cell keeps a lower bound of its squared distance and the
     per-dimension terms of that bound. */
  template <int Dim>
  OMPL_DEFORM_CLONES_NO_FMA void run(const double* q, Heap& heap) const {
    const int dd = Dim > 0 ? Dim : d;
    constexpr int kStack = 64;  // pending cells: at most one per level, depth < 32
    constexpr int kFixed = Dim > 0 ? Dim : 8;
    double fixedStore[kFixed * (kStack + 1)];
    std::vector<double> dynamicStore;
    double* store = fixedStore;  // slot s (< kStack): gaps of pending cell s; kStack: current
    if (dd > kFixed) {
      dynamicStore.resize(static_cast<size_t>(dd) * (kStack + 1));
      store = dynamicStore.data();
    }
    double* cur = store + static_cast<size_t>(kStack) * dd;
    int pendingNode[kStack];
    double pendingD2[kStack];
    double rootD2 = 0;
    for (int j = 0; j < dd; ++j) {
      const double t = q[j] < lo[j] ? lo[j] - q[j] : q[j] > hi[j] ? q[j] - hi[j] : 0.0;
      store[j] = t * t;
      rootD2 += store[j];
    }
    pendingNode[0] = 0;
    pendingD2[0] = rootD2;
    int top = 1;
    while (top > 0) {
      --top;
      const double minD2 = pendingD2[top];
      if (minD2 > heap.bound()) continue;
      std::copy(store + static_cast<size_t>(top) * dd, store + static_cast<size_t>(top + 1) * dd,
                cur);
      int id = pendingNode[top];
      for (;;) {
        const Node& node = nodes[id];
        if (node.child1 < 0) {
          scanLeaf<Dim>(node, q, heap);
          break;
        }
        const double v = q[node.dim];
        const double diff1 = v - node.divLow, diff2 = v - node.divHigh;
        const bool lowFirst = diff1 + diff2 < 0;
        const double cut = lowFirst ? diff2 * diff2 : diff1 * diff1;
        const double otherD2 = minD2 + cut - cur[node.dim];
        if (otherD2 <= heap.bound()) {  // the bound only shrinks: else never needed
          double* g = store + static_cast<size_t>(top) * dd;
          std::copy(cur, cur + dd, g);
          g[node.dim] = cut;
          pendingNode[top] = lowFirst ? node.child2 : node.child1;
          pendingD2[top] = otherD2;
          ++top;
        }
        id = lowFirst ? node.child1 : node.child2;
      }
    }
  }

  void knn(const double* q, Heap& heap) const {
    // The trajectory features have 5 (2D) or 7 (3D) dimensions: unrolled coordinate loops.
    if (d == 5)
      run<5>(q, heap);
    else if (d == 7)
      run<7>(q, heap);
    else
      run<-1>(q, heap);
  }
};

NeighbourIndex::NeighbourIndex(RowMatrix points) : points_(std::move(points)) {
  if (points_.rows() == 0) throw GpError("NeighbourIndex: no points");
  if (!points_.allFinite()) throw GpError("NeighbourIndex: non-finite point");
  tree_ = std::make_unique<Tree>(points_);
}

NeighbourIndex::~NeighbourIndex() = default;

int NeighbourIndex::knn(const double* query, int k, int* indices, double* d2) const {
  k = std::min(k, size());
  if (k <= 0) return 0;
  Heap heap(k, indices, d2);
  tree_->knn(query, heap);
  return heap.finish();
}

int NeighbourIndex::bruteForce(const double* query, int k, int* indices, double* d2) const {
  k = std::min(k, size());
  const int n = size(), d = dim();
  std::vector<double> dist(n);
  for (int i = 0; i < n; ++i) {
    double s = 0;
    for (int j = 0; j < d; ++j) {
      const double t = points_(i, j) - query[j];
      s += t * t;
    }
    dist[i] = s;
  }
  std::vector<int> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  std::partial_sort(idx.begin(), idx.begin() + k, idx.end(), [&](int a, int b) {
    return dist[a] < dist[b] || (dist[a] == dist[b] && a < b);
  });
  for (int i = 0; i < k; ++i) {
    indices[i] = idx[i];
    d2[i] = dist[idx[i]];
  }
  return k;
}

}  // namespace ompl_deform::gp
