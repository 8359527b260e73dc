#include "ompl_deform/gp/NeighborIndex.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "ompl_deform/gp/FastMath.h"
#include "ompl_deform/gp/GpError.h"

namespace ompl_deform::gp {
namespace {

/* Points per leaf at most. Leaves are scanned with a loop over their points that vectorises,
   so large leaves pay: 64 is the fastest of 16, 32 and 64 on the shipped data sets
   (GPD-NN, M = 50; docs/performance.md). */
constexpr int kLeafSize = 64;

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

/* A k-d tree with buckets of up to kLeafSize points (median splits on the widest dimension)
   that bounds each node by its points' own bounding box: the trajectory features lie on a
   lower-dimensional manifold, so these boxes are much tighter than the cells of the splits.
   Hand-written rather than nanoflann because nanoflann reads each point through an index and
   evaluates one distance at a time; here each leaf's points lie contiguously per coordinate
   (SoA), so a leaf's distances are one vector loop. The sum over coordinates runs in the same
   order as bruteForce(), so distances agree to the bit. */
struct NeighborIndex::Tree {
  struct Node {
    int begin, end;                // positions of the node's points
    int child1 = -1, child2 = -1;  // children (-1: a leaf)
  };
  int d = 0, n = 0;
  std::vector<Node> nodes;
  std::vector<double> boxes;  // node i's bounding box: lo at 2 d i, hi at 2 d i + d
  std::vector<int> original;  // position -> row of the point matrix
  std::vector<double> soa;    // coordinate j of position p at soa[j * n + p]

  explicit Tree(const RowMatrix& pts)
      : d(static_cast<int>(pts.cols())), n(static_cast<int>(pts.rows())) {
    original.resize(n);
    std::iota(original.begin(), original.end(), 0);
    nodes.reserve(2 * (n / kLeafSize + 1));
    boxes.reserve(nodes.capacity() * 2 * d);
    build(pts, 0, n);
    soa.resize(static_cast<size_t>(d) * n);
    for (int p = 0; p < n; ++p)
      for (int j = 0; j < d; ++j) soa[static_cast<size_t>(j) * n + p] = pts(original[p], j);
  }

  /* Node over positions [begin, end): its points' bounding box, split at the median of its
     widest dimension until at most kLeafSize points remain. */
  int build(const RowMatrix& pts, int begin, int end) {
    const int id = static_cast<int>(nodes.size());
    nodes.push_back(Node{begin, end});
    boxes.resize(boxes.size() + 2 * d);
    double* box = boxes.data() + static_cast<size_t>(id) * 2 * d;
    int dim = 0;
    for (int j = 0; j < d; ++j) {
      double a = std::numeric_limits<double>::infinity(), b = -a;
      for (int p = begin; p < end; ++p) {
        a = std::min(a, pts(original[p], j));
        b = std::max(b, pts(original[p], j));
      }
      box[j] = a;
      box[d + j] = b;
      if (b - a > box[d + dim] - box[dim]) dim = j;
    }
    if (end - begin <= kLeafSize) return id;
    const int mid = begin + (end - begin) / 2;
    std::nth_element(original.begin() + begin, original.begin() + mid, original.begin() + end,
                     [&](int a, int b) { return pts(a, dim) < pts(b, dim); });
    const int c1 = build(pts, begin, mid);
    const int c2 = build(pts, mid, end);
    nodes[id].child1 = c1;
    nodes[id].child2 = c2;
    return id;
  }

  /* Squared distance from \p q to the bounding box of node \p id: per coordinate the same
     subtraction and square as a point's distance, summed in the same order, so by monotone
     rounding never above the computed distance of a point in the box. */
  template <int Dim>
  double boxD2(int id, const double* q) const {
    const int dd = Dim > 0 ? Dim : d;
    const double* box = boxes.data() + static_cast<size_t>(id) * 2 * dd;
    double s = 0;
    for (int j = 0; j < dd; ++j) {
      // At most one of the two gaps is positive; adding 0 is exact. Branch-free.
      const double t = std::max(box[j] - q[j], 0.0) + std::max(q[j] - box[dd + j], 0.0);
      s += t * t;
    }
    return s;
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

  /* Depth-first search, nearer child (by box distance) first, with an explicit stack, so that
     the whole search is one function, compiled once per clone (without FMA, so that
     distances round as in bruteForce()). Cells whose box is farther than the k-th nearest
     so far are skipped. */
  template <int Dim>
  OMPL_DEFORM_CLONES_NO_FMA void run(const double* q, Heap& heap) const {
    constexpr int kStack = 64;  // pending cells: at most one per level, depth < 32
    int pendingNode[kStack];
    double pendingD2[kStack];
    pendingNode[0] = 0;
    pendingD2[0] = boxD2<Dim>(0, q);
    int top = 1;
    while (top > 0) {
      --top;
      if (pendingD2[top] > heap.bound()) continue;
      int id = pendingNode[top];
      for (;;) {
        const Node& node = nodes[id];
        if (node.child1 < 0) {
          scanLeaf<Dim>(node, q, heap);
          break;
        }
        const double d1 = boxD2<Dim>(node.child1, q), d2 = boxD2<Dim>(node.child2, q);
        const bool firstNearer = d1 <= d2;
        const double nearD2 = firstNearer ? d1 : d2, farD2 = firstNearer ? d2 : d1;
        const double bound = heap.bound();
        if (farD2 <= bound) {  // the bound only shrinks: else never needed
          pendingNode[top] = firstNearer ? node.child2 : node.child1;
          pendingD2[top] = farD2;
          ++top;
        }
        if (nearD2 > bound) break;
        id = firstNearer ? node.child1 : node.child2;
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

NeighborIndex::NeighborIndex(RowMatrix points) : points_(std::move(points)) {
  if (points_.rows() == 0) throw GpError("NeighborIndex: no points");
  if (!points_.allFinite()) throw GpError("NeighborIndex: non-finite point");
  tree_ = std::make_unique<Tree>(points_);
}

NeighborIndex::~NeighborIndex() = default;

int NeighborIndex::knn(const double* query, int k, int* indices, double* d2) const {
  k = std::min(k, size());
  if (k <= 0) return 0;
  Heap heap(k, indices, d2);
  tree_->knn(query, heap);
  return heap.finish();
}

int NeighborIndex::bruteForce(const double* query, int k, int* indices, double* d2) const {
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
