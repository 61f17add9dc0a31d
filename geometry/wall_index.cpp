#include "geometry/wall_index.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/wall_piece.hpp"

namespace vj {

std::size_t edge_total(const std::vector<Wall>& walls) {
  std::size_t n = 0;
  for (const Wall& w : walls) n += w.edge_count();
  return n;
}

namespace {
double along(Vec2 p, int axis) { return axis == 0 ? p.x : p.y; }
// The edge's extent along the axis (an arc's reaches past its ends).
void extent(const WallPiece& e, int axis, double& lo, double& hi) {
  const PieceBox b = piece_box(e);
  lo = axis == 0 ? b.x0 : b.y0;
  hi = axis == 0 ? b.x1 : b.y1;
}
}  // namespace

WallIndex::WallIndex(const std::vector<Wall>& walls)
    : data_(walls.data()),
      walls_(walls.size()),
      edges_(edge_total(walls)),
      x_(walls, edges_, 0),
      y_(walls, edges_, 1),
      chains_(walls),
      outside_runs_x_(walls, edges_, 0, &chains_) {}

WallIndex::Axis::Axis(const std::vector<Wall>& walls, std::size_t edges, int axis, const EdgeChains* skip) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Wall& w : walls) {
    for (const Vec2& p : w.points) lo = std::min(lo, along(p, axis)), hi = std::max(hi, along(p, axis));
    if (w.has_arcs())
      for (std::size_t e = 0; e < w.edge_count(); ++e) {
        double a = 0.0, b = 0.0;
        extent(w.piece(e), axis, a, b);
        lo = std::min(lo, a), hi = std::max(hi, b);
      }
  }
  auto skipped = [skip](std::uint32_t w, std::uint32_t e) { return skip && skip->holds(w, e); };
  if (!(hi > lo)) {  // no extent along the axis: every edge in the long list
    for (std::uint32_t w = 0; w < walls.size(); ++w)
      for (std::uint32_t e = 0; e < walls[w].edge_count(); ++e)
        if (!skipped(w, e)) long_.push_back({w, e});
    return;
  }
  // About one bucket per edge, of equal width over the walls' range.
  buckets_ = static_cast<int>(std::clamp<std::size_t>(edges, 1, 1 << 20));
  v0_ = lo;
  width_ = (hi - lo) / buckets_;
  std::vector<std::vector<EdgeRef>> lists(static_cast<std::size_t>(buckets_));
  std::vector<std::vector<int>> firsts(static_cast<std::size_t>(buckets_));
  for (std::uint32_t w = 0; w < walls.size(); ++w)
    for (std::uint32_t e = 0; e < walls[w].edge_count(); ++e) {
      if (skipped(w, e)) continue;
      double a = 0.0, b = 0.0;
      extent(walls[w].piece(e), axis, a, b);
      const int b0 = bucket(a), b1 = bucket(b);
      if (b1 - b0 >= kMaxBucketsPerEdge) {
        long_.push_back({w, e});
        continue;
      }
      for (int k = b0; k <= b1; ++k) {
        lists[static_cast<std::size_t>(k)].push_back({w, e});
        firsts[static_cast<std::size_t>(k)].push_back(b0);
      }
    }
  start_.assign(static_cast<std::size_t>(buckets_) + 1, 0);
  for (std::size_t k = 0; k < lists.size(); ++k) {
    start_[k + 1] = start_[k] + static_cast<std::uint32_t>(lists[k].size());
    items_.insert(items_.end(), lists[k].begin(), lists[k].end());
    first_bucket_.insert(first_bucket_.end(), firsts[k].begin(), firsts[k].end());
  }
}

int WallIndex::Axis::bucket(double v) const {
  const double k = std::floor((v - v0_) / width_);
  if (!(k > 0.0)) return 0;  // NaN too
  return k >= buckets_ - 1 ? buckets_ - 1 : static_cast<int>(k);
}

void WallIndex::Axis::query(double lo, double hi, std::vector<EdgeRef>& out) const {
  out = long_;
  if (buckets_ > 0 && !(hi < lo)) {
    // The buckets [lo, hi] touches (floor is monotone, so an edge whose extent meets [lo, hi] has
    // a bucket among them); an edge is reported from the first of them it registered in.
    const bool nan = !(lo == lo) || !(hi == hi);  // a NaN bound: every bucket, as a full scan would see
    const int q0 = nan ? 0 : bucket(lo), q1 = nan ? buckets_ - 1 : bucket(hi);
    for (int k = q0; k <= q1; ++k)
      for (std::uint32_t i = start_[static_cast<std::size_t>(k)]; i < start_[static_cast<std::size_t>(k) + 1]; ++i)
        if (std::max(first_bucket_[i], q0) == k) out.push_back(items_[i]);
  }
}

bool WallIndex::built_from(const std::vector<Wall>& walls) const {
  return walls.data() == data_ && walls.size() == walls_ && edge_total(walls) == edges_;
}

}  // namespace vj
