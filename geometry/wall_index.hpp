// A broad phase over the walls' edges (after Box2D's broad phase: the narrow tests stay as they
// are, only the candidates they see get fewer): a slice at X = u for a contact of radius rho needs
// only the edges whose x-extent, grown by rho, holds u (geometry/vertical_slice.cpp skips every
// other edge anyway, and a closed wall's crossings of X = u come from edges whose x-extent holds
// u). The index answers that query from buckets along x, so a slice costs the edges near the link
// rather than every edge of a detailed profile (issue 26, item 4).
//  - Built once per evaluation (with_wall_index), kept in the Joint it belongs to; a query checks
//    the walls are still the ones it was built from (their storage and edge count) and otherwise
//    is not used.
//  - Long edges (spanning more than kMaxBucketsPerEdge buckets: the plates' far edges) sit in one
//    list every query sees.
//  - A query returns each candidate edge once, in no particular order; what needs a closed wall's
//    edges together (its crossings of a line) groups them by wall itself, as the full scan does:
//    answers are identical, bit for bit.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "geometry/edge_chains.hpp"
#include "geometry/shapes.hpp"

namespace vj {

struct EdgeRef {
  std::uint32_t wall = 0, edge = 0;
};

class WallIndex {
 public:
  explicit WallIndex(const std::vector<Wall>& walls);
  // Whether the index was built from these walls (their storage and edge count).
  bool built_from(const std::vector<Wall>& walls) const;
  // Every edge with x_lo - rho <= u <= x_hi + rho (and possibly a few more), each once.
  void query(double u, double rho, std::vector<EdgeRef>& out) const { query_x(u - rho, u + rho, out); }
  // Every edge whose extent along x (along y) meets [lo, hi], and possibly a few more, each once.
  void query_x(double lo, double hi, std::vector<EdgeRef>& out) const { x_.query(lo, hi, out); }
  void query_y(double lo, double hi, std::vector<EdgeRef>& out) const { y_.query(lo, hi, out); }
  // For a slice of a contact of radius rho > 0: the edges query() gives that are not in a long
  // monotone run; the runs answer for theirs (chains()).
  void query_outside_runs(double u, double rho, std::vector<EdgeRef>& out) const { outside_runs_x_.query(u - rho, u + rho, out); }
  void query_x_outside_runs(double lo, double hi, std::vector<EdgeRef>& out) const { outside_runs_x_.query(lo, hi, out); }
  const EdgeChains& chains() const { return chains_; }
  std::size_t edges() const { return edges_; }

  static constexpr int kMaxBucketsPerEdge = 8;
  static constexpr std::size_t kMinEdges = 48;  // below this a full scan is faster

 private:
  // Buckets along one axis.
  class Axis {
   public:
    // skip: edges left out (null: none).
    Axis(const std::vector<Wall>& walls, std::size_t edges, int axis, const EdgeChains* skip = nullptr);
    void query(double lo, double hi, std::vector<EdgeRef>& out) const;

   private:
    int bucket(double v) const;
    double v0_ = 0.0, width_ = 1.0;
    int buckets_ = 0;
    std::vector<std::uint32_t> start_;  // bucket b's edges: items_[start_[b] .. start_[b + 1])
    std::vector<EdgeRef> items_;
    std::vector<int> first_bucket_;     // per item: the first bucket its edge registered in
    std::vector<EdgeRef> long_;         // edges every query sees
  };
  const Wall* data_ = nullptr;
  std::size_t walls_ = 0, edges_ = 0;
  Axis x_, y_;
  EdgeChains chains_;
  Axis outside_runs_x_;
};

// The number of edges of all walls.
std::size_t edge_total(const std::vector<Wall>& walls);

}  // namespace vj
