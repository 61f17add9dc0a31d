#include "objectives/blocked.hpp"

#include <algorithm>
#include <cmath>
#include <vector>
#include <sstream>

#include "geometry/distance.hpp"

namespace vj {

namespace {

// A violation on one straight piece of a contact's path, p(s) = p0 + s (p1 - p0), s in [0, 1].
struct PieceHit {
  bool hit = false;
  double s = 0.0;
  int edge = -1;
  double clearance = 0.0;
};

// Earliest s at which the piece enters the interior of closed wall w by more than tol.
PieceHit piece_enters_polygon(Vec2 p0, Vec2 p1, const Wall& w, double tol) {
  std::vector<double> cuts = {0.0, 1.0};
  for (std::size_t e = 0; e < w.edge_count(); ++e) {
    const SegmentSegmentResult r = segment_segment_distance(p0, p1, w.edge_start(e), w.edge_end(e));
    if (r.distance == 0.0) cuts.push_back(r.s);
  }
  std::sort(cuts.begin(), cuts.end());
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double s = 0.5 * (cuts[k] + cuts[k + 1]);
    const PointWallResult d = point_wall_distance(p0 + s * (p1 - p0), w);
    if (d.inside && d.distance > tol) return {true, cuts[k], static_cast<int>(d.edge), -d.distance};
  }
  return {};
}

// The first s in [0, s_near] at which p(s) comes closer than `need` to segment ab. The distance
// from a point moving on a line to a segment is convex in s, so it falls monotonically up to
// its minimum at s_near: bisection finds the entry.
double entry_parameter(Vec2 p0, Vec2 p1, Vec2 a, Vec2 b, double need, double s_near) {
  auto dist = [&](double s) { return point_segment_distance(p0 + s * (p1 - p0), a, b).distance; };
  if (dist(0.0) < need) return 0.0;
  double lo = 0.0, hi = s_near;
  for (int k = 0; k < 100 && hi - lo > 1e-15; ++k) {
    const double m = 0.5 * (lo + hi);
    (dist(m) < need ? hi : lo) = m;
  }
  return hi;
}

PieceHit check_piece(Vec2 p0, Vec2 p1, double radius, const Wall& w, double tol) {
  PieceHit best;
  if (radius > tol) {
    for (std::size_t e = 0; e < w.edge_count(); ++e) {
      const Vec2 a = w.edge_start(e), b = w.edge_end(e);
      const SegmentSegmentResult r = segment_segment_distance(p0, p1, a, b);
      const double clearance = r.distance - radius;
      if (clearance >= -tol) continue;
      const double s = entry_parameter(p0, p1, a, b, radius - tol, r.s);
      if (!best.hit || s < best.s) best = {true, s, static_cast<int>(e), clearance};
    }
    if (!best.hit && w.closed && point_wall_distance(p0, w).inside) best = {true, 0.0, 0, -radius};
    return best;
  }
  if (w.closed) return piece_enters_polygon(p0, p1, w, tol);
  // A point contact against a thin wall: blocked by a proper crossing only (touching is allowed).
  const Vec2 d = p1 - p0;
  for (std::size_t e = 0; e < w.edge_count(); ++e) {
    const Vec2 a = w.edge_start(e), b = w.edge_end(e);
    const double la = norm(b - a), lp = norm(d);
    if (la == 0.0 || lp == 0.0) continue;
    const double sa = cross(d, a - p0) / lp, sb = cross(d, b - p0) / lp;
    const double s0 = cross(b - a, p0 - a) / la, s1 = cross(b - a, p1 - a) / la;
    const bool proper = ((sa > tol && sb < -tol) || (sa < -tol && sb > tol)) &&
                        ((s0 > tol && s1 < -tol) || (s0 < -tol && s1 > tol));
    if (!proper) continue;
    const double s = s0 / (s0 - s1);
    if (!best.hit || s < best.s) best = {true, s, static_cast<int>(e), 0.0};
  }
  return best;
}

}  // namespace

BlockedReport check_desired_path(const Joint& j, Interval window, double tol) {
  BlockedReport rep;
  const Vec2 dir2{1.0, std::tan(j.theta)};
  for (std::size_t i = 0; i < j.contacts.size(); ++i) {
    // A shape that is not a circle: the disks inside it, half its rounding radius apart (each one's
    // collision is the shape's).
    for (const InnerDisk& disk : inner_disks(j.contacts[i].shape, 0.5 * piece_radius(j.contacts[i].shape))) {
      const Contact c{j.contacts[i].name, j.contacts[i].center + disk.offset, Circle{disk.radius}};
      // Piece 1: x from window.lo to min(0, window.hi); piece 2: x from max(0, window.lo) to hi.
      struct Piece { double x0, x1; Vec2 p0, p1; };
      std::vector<Piece> pieces;
      const Vec2 a = c.center;
      if (window.lo < 0.0) {
        const double x1 = std::min(0.0, window.hi);
        pieces.push_back({window.lo, x1, a + Vec2{window.lo, 0.0}, a + Vec2{x1, 0.0}});
      }
      if (window.hi > 0.0) {
        const double x0 = std::max(0.0, window.lo);
        pieces.push_back({x0, window.hi, a + x0 * dir2, a + window.hi * dir2});
      }
      for (const Piece& p : pieces) {
        for (std::size_t wi = 0; wi < j.walls.size(); ++wi) {
          const PieceHit h = check_piece(p.p0, p.p1, inscribed_radius(c.shape), j.walls[wi], tol);
          if (!h.hit) continue;
          const double x = p.x0 + h.s * (p.x1 - p.x0);
          if (!rep.blocked || x < rep.x) {
            rep.blocked = true;
            rep.contact = static_cast<int>(i);
            rep.wall = static_cast<int>(wi);
            rep.edge = h.edge;
            rep.x = x;
            rep.clearance = h.clearance;
          }
        }
      }
    }
  }
  if (rep.blocked) {
    std::ostringstream os;
    os << "contact " << j.contacts[rep.contact].name << " meets wall " << rep.wall << " (edge "
       << rep.edge << ") at x = " << rep.x << " (clearance " << rep.clearance << ")";
    rep.what = os.str();
  }
  return rep;
}

}  // namespace vj
