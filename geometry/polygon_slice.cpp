#include "geometry/polygon_slice.hpp"

#include "geometry/wall_piece.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "geometry/convex_pieces.hpp"
#include "geometry/wall_index.hpp"

namespace vj {

Interval parallelogram_on_vertical_line(Vec2 a, Vec2 b, Vec2 p, Vec2 q, double u) {
  const Vec2 c[4] = {a - p, a - q, b - q, b - p};
  Interval out{kInf, -kInf};
  for (int k = 0; k < 4; ++k) {
    const Vec2 s = c[k], t = c[(k + 1) % 4];
    if ((s.x - u) * (t.x - u) > 0.0) continue;  // the edge lies on one side of the line
    if (s.x == t.x) {
      out.lo = std::min({out.lo, s.y, t.y});
      out.hi = std::max({out.hi, s.y, t.y});
    } else {
      const double y = s.y + (u - s.x) * (t.y - s.y) / (t.x - s.x);
      out.lo = std::min(out.lo, y);
      out.hi = std::max(out.hi, y);
    }
  }
  return out;
}

namespace {

// The even-odd inside of the closed outline pts on the line X = u: intervals of Y, each shrunk by
// tol at both ends, appended to out (half-open crossings, so each vertex counts once).
void inside_on_line(const std::vector<Vec2>& pts, double u, double shift, double tol, std::vector<double>& ys,
                    std::vector<Barrier>& out) {
  ys.clear();
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const Vec2 a = pts[k], b = pts[(k + 1) % pts.size()];
    if ((a.x <= u) != (b.x <= u)) ys.push_back(a.y + (u - a.x) * (b.y - a.y) / (b.x - a.x));
  }
  std::sort(ys.begin(), ys.end());
  for (std::size_t k = 0; k + 1 < ys.size(); k += 2) {
    const double lo = ys[k] + shift + tol, hi = ys[k + 1] + shift - tol;
    if (lo < hi) out.push_back({lo, hi, false});
  }
}

}  // namespace

void rounded_polygon_rooms(const std::vector<Wall>& walls, const std::vector<Vec2>& poly, double r, double u,
                           const SliceOptions& opt, std::vector<Interval>& out, const std::vector<std::vector<int>>* pieces) {
  if (poly.size() > 1 && any_arcs(walls))  // a polygon's rooms read straight edges only
    throw std::invalid_argument("an arc wall edge against a contact that is not a circle: not supported");
  if (poly.size() == 1) {  // a circle about its one vertex
    rooms_on_vertical_line(walls, r, u + poly[0].x, opt, out);
    for (Interval& s : out) {
      s.lo -= poly[0].y;
      s.hi -= poly[0].y;
    }
    return;
  }
  thread_local std::vector<Barrier> barriers;
  thread_local std::vector<double> ys;
  thread_local std::vector<Vec2> moved, piece_pts;
  thread_local std::vector<EdgeRef> candidates;
  thread_local std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  barriers.clear();
  const double rho = r - opt.tol;
  const std::size_t n = poly.size(), n_edges = n == 2 ? 1 : n;
  double reach_x = 0.0;
  for (const Vec2& v : poly) reach_x = std::max(reach_x, std::fabs(v.x));
  reach_x += std::max(rho, 0.0);
  auto add = [&](Interval c) {
    if (!c.empty()) barriers.push_back({c.lo, c.hi, false});
  };
  // Every edge whose x-range comes within the shape's reach of the line (wall, edge).
  edges.clear();
  if (opt.index && opt.index->built_from(walls)) {
    opt.index->query(u, reach_x, candidates);
    for (const EdgeRef& c : candidates) edges.push_back({c.wall, static_cast<std::uint32_t>(c.edge)});
    std::sort(edges.begin(), edges.end());
  } else {
    for (std::uint32_t w = 0; w < walls.size(); ++w)
      for (std::size_t e = 0; e < walls[w].edge_count(); ++e) {
        const Vec2 a = walls[w].edge_start(e), b = walls[w].edge_end(e);
        if (std::max(a.x, b.x) < u - reach_x || std::min(a.x, b.x) > u + reach_x) continue;
        edges.push_back({w, static_cast<std::uint32_t>(e)});
      }
  }
  // A convex polygon (a capsule, a triangle, ...) with a rounding: against each wall edge one
  // convex set, ab (+) -P grown by the rounding, whose boundary is -P's edges facing back from
  // ab (at a) and facing forward (at b) and the two bridges from -P's vertices extreme across ab;
  // its section is the span of those pieces' capsules: n + 2 capsules and one barrier per wall
  // edge. A polygon that is not convex is the union of its convex pieces, each grown by the
  // rounding: the same for each piece.
  const auto convex_barriers = [&](const std::vector<Vec2>& piece, double orientation) {
    const std::size_t m = piece.size(), m_edges = m == 2 ? 1 : m;
    for (const auto& [wi, e] : edges) {
      const Wall& w = walls[wi];
      const Vec2 a = w.edge_start(e), b = w.edge_end(e), d = b - a, across = perp(d);
      Interval span{kInf, -kInf};
      const auto take = [&span](Interval c) {
        if (!c.empty()) span = {std::min(span.lo, c.lo), std::max(span.hi, c.hi)};
      };
      // Each vertex's height across ab: the extremes carry the bridges, and an edge of -P from -p
      // to -q faces forward (its outward normal along d) when orientation (s_p - s_q) > 0, back
      // when < 0, and lies along ab when 0: then both its copies are the boundary (one quantity
      // for both decisions, so they agree in rounding).
      thread_local std::vector<double> height;
      height.resize(m);
      std::size_t lo_k = 0, hi_k = 0;
      for (std::size_t k = 0; k < m; ++k) {
        height[k] = dot(piece[k], across);
        if (height[k] > height[hi_k]) hi_k = k;
        if (height[k] < height[lo_k]) lo_k = k;
      }
      for (std::size_t k = 0; k < m_edges; ++k) {
        const Vec2 p = piece[k], q = piece[(k + 1) % m];
        const double facing = m == 2 ? 0.0 : orientation * (height[k] - height[(k + 1) % m]);
        if (facing <= 0.0) take(capsule_on_vertical_line(a - p, a - q, rho, u));
        if (facing >= 0.0) take(capsule_on_vertical_line(b - p, b - q, rho, u));
      }
      take(capsule_on_vertical_line(a - piece[lo_k], b - piece[lo_k], rho, u));
      take(capsule_on_vertical_line(a - piece[hi_k], b - piece[hi_k], rho, u));
      add(span);
    }
  };
  const double orientation = n >= 3 ? convex_orientation(poly) : 1.0;
  if (rho > 0.0 && orientation != 0.0) {
    convex_barriers(poly, orientation);
  } else if (rho > 0.0 && pieces && !pieces->empty()) {
    for (const std::vector<int>& piece : *pieces) {
      piece_pts.clear();
      for (int k : piece) piece_pts.push_back(poly[static_cast<std::size_t>(k)]);
      convex_barriers(piece_pts, 1.0);  // counter-clockwise, turned with the polygon
    }
  } else {
  for (const auto& [wi, e] : edges) {
    const Wall& w = walls[wi];
    const Vec2 a = w.edge_start(e), b = w.edge_end(e);
    const double wall_lo = std::min(a.x, b.x), wall_hi = std::max(a.x, b.x);
    for (std::size_t k = 0; k < n_edges; ++k) {
      const Vec2 p = poly[k], q = poly[(k + 1) % n];
      // Everything this pair blocks lies within (ab (-) pq) (+) the disk: beside it, nothing.
      if (u < wall_lo - std::max(p.x, q.x) - std::max(rho, 0.0) || u > wall_hi - std::min(p.x, q.x) + std::max(rho, 0.0)) continue;
      // The two edges crossing: the parallelogram's own interval, shrunk by the tolerance.
      Interval x = parallelogram_on_vertical_line(a, b, p, q, u);
      x.lo += opt.tol;
      x.hi -= opt.tol;
      add(x);
      if (rho > 0.0) {
        add(capsule_on_vertical_line(a - p, b - p, rho, u));  // vertex p against the wall edge
        add(capsule_on_vertical_line(a - p, a - q, rho, u));  // wall vertex a against the edge pq
        // An open wall's last vertex starts no edge: its capsules here.
        if (!w.closed && e + 1 == w.edge_count()) add(capsule_on_vertical_line(b - p, b - q, rho, u));
      }
      if (rho > 0.0 && n == 2) add(capsule_on_vertical_line(a - q, b - q, rho, u));  // a capsule's second end
    }
    if (n >= 3) {
      // A wall inside the polygon: its vertex a in the polygon's inside, a - P holding C.
      moved.clear();
      for (const Vec2& v : poly) moved.push_back(a - v);
      inside_on_line(moved, u, 0.0, opt.tol, ys, barriers);
    }
  }
  }
  // The shape inside a closed wall: its first vertex inside the outline (the line through it).
  const Vec2 v0 = poly[0];
  for (std::size_t k = 0; k < edges.size();) {
    const std::uint32_t wi = edges[k].first;
    std::size_t end = k;
    while (end < edges.size() && edges[end].first == wi) ++end;
    const Wall& w = walls[wi];
    if (w.closed) {
      ys.clear();
      for (std::size_t m = k; m < end; ++m) {
        const Vec2 a = w.edge_start(edges[m].second), b = w.edge_end(edges[m].second);
        const double x0 = u + v0.x;
        if ((a.x <= x0) != (b.x <= x0)) ys.push_back(a.y + (x0 - a.x) * (b.y - a.y) / (b.x - a.x));
      }
      std::sort(ys.begin(), ys.end());
      for (std::size_t m = 0; m + 1 < ys.size(); m += 2) {
        const double lo = ys[m] - v0.y + opt.tol, hi = ys[m + 1] - v0.y - opt.tol;
        if (lo < hi) barriers.push_back({lo, hi, false});
      }
    }
    k = end;
  }
  std::sort(barriers.begin(), barriers.end(), [](const Barrier& p, const Barrier& q) { return p.lo < q.lo; });
  out.clear();
  double lo = -kInf;
  for (const Barrier& b : barriers) {
    if (lo < b.lo) out.push_back({lo, b.lo});  // barriers that touch leave no room between them, as the circle's
    lo = std::max(lo, b.hi);
  }
  out.push_back({lo, kInf});
}

}  // namespace vj
