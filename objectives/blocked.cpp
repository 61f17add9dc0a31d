#include "objectives/blocked.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <variant>
#include <vector>

#include "geometry/convex_hull.hpp"
#include "geometry/distance.hpp"
#include "geometry/wall_piece.hpp"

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
  thread_local std::vector<SegmentMeet> meets;
  for (std::size_t e = 0; e < w.edge_count(); ++e) {
    const WallPiece piece = w.piece(e);
    if (!piece.straight()) {  // an arc: every point where the piece meets it
      meets.clear();
      segment_meets_arc(p0, p1, piece, meets);
      for (const SegmentMeet& m : meets) cuts.push_back(m.s);
      continue;
    }
    const SegmentSegmentResult r = segment_segment_distance(p0, p1, piece.a, piece.b);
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
      const WallPiece piece = w.piece(e);
      if (!piece.straight()) {  // an arc: the entry in closed form (geometry/wall_piece.hpp)
        const double clearance = segment_piece_distance(p0, p1, piece) - radius;
        if (clearance >= -tol) continue;
        const double s = std::max(first_within_arc(p0, p1, piece, radius - tol), 0.0);
        if (!best.hit || s < best.s) best = {true, s, static_cast<int>(e), clearance};
        continue;
      }
      const Vec2 a = piece.a, b = piece.b;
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
  thread_local std::vector<SegmentMeet> meets;
  for (std::size_t e = 0; e < w.edge_count(); ++e) {
    const WallPiece piece = w.piece(e);
    if (!piece.straight()) {
      // An arc: crossed where the path meets it other than tangentially, away from its ends by
      // more than tol (an end is the neighbouring edge's, tested there).
      meets.clear();
      segment_meets_arc(p0, p1, piece, meets);
      for (const SegmentMeet& m : meets) {
        const Vec2 q = p0 + m.s * d;
        if (m.tangent || norm(q - piece.a) <= tol || norm(q - piece.b) <= tol || m.s * norm(d) <= tol || (1.0 - m.s) * norm(d) <= tol) continue;
        if (!best.hit || m.s < best.s) best = {true, m.s, static_cast<int>(e), 0.0};
      }
      continue;
    }
    const Vec2 a = piece.a, b = piece.b;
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


// A shape that is not a disk translated along one straight piece of its center's path (psi = 0):
// each outline piece (p, q) sweeps exactly the parallelogram of its ends at both places, so the
// shape is blocked on [0, s] when some such parallelogram comes within the rounding (less tol) of a
// wall edge, or when it starts inside a closed wall or with a wall vertex inside its polygon (a wall
// cannot enter the polygon's inside later without crossing its outline). The sweep over [0, s]
// grows with s, so bisection finds the entry.
PieceHit check_shaped_piece(const ContactShape& shape, Vec2 p0, Vec2 p1, const Wall& w, double tol) {
  const double rho = piece_radius(shape) - tol;
  const std::vector<OutlinePiece> pieces = outline_pieces(shape);
  const RoundedPolygon& rp = std::get<RoundedPolygon>(shape);
  // Distance from the sweep over [0, s] to the wall (its closest edge), and that edge.
  auto sweep_distance = [&](double s, int* edge) {
    const Vec2 ps = p0 + s * (p1 - p0);
    double best = kInf;
    for (const OutlinePiece& k : pieces) {
      const std::vector<Vec2> h = convex_hull({p0 + k.p, p0 + k.q, ps + k.p, ps + k.q});
      for (std::size_t e = 0; e < w.edge_count(); ++e) {
        const double d = hull_piece_distance(h, w.piece(e));
        if (d < best) { best = d; if (edge) *edge = static_cast<int>(e); }
      }
    }
    return best;
  };
  // A sharp polygon (no rounding) counts touching as blocked: conservative (docs/evaluator.md).
  auto blocked_by = [&](double d) { return rho > 0.0 ? d < rho : d == 0.0; };
  PieceHit hit;
  // At the start: inside a closed wall, or a wall vertex inside the polygon.
  const bool inside_wall = w.closed && point_wall_distance(p0 + rp.polygon[0], w).inside &&
                           point_wall_distance(p0 + rp.polygon[0], w).distance > tol;
  bool wall_inside = false;
  if (rp.polygon.size() >= 3 && !w.points.empty()) {
    std::vector<Vec2> placed;
    for (const Vec2& v : rp.polygon) placed.push_back(p0 + v);
    wall_inside = point_in_polygon(w.points[0], Wall{placed, true});
  }
  if (inside_wall || wall_inside) return {true, 0.0, 0, -piece_radius(shape)};
  int edge = -1;
  const double d1 = sweep_distance(1.0, &edge);
  if (!blocked_by(d1)) return hit;
  double lo = 0.0, hi = 1.0;
  if (blocked_by(sweep_distance(0.0, nullptr))) hi = 0.0;
  for (int k = 0; k < 60 && hi - lo > 1e-15; ++k) {
    const double m = 0.5 * (lo + hi);
    (blocked_by(sweep_distance(m, nullptr)) ? hi : lo) = m;
  }
  return {true, hi, edge, d1 - piece_radius(shape)};
}

}  // namespace

BlockedReport check_desired_path(const Joint& j, Interval window, double tol) {
  BlockedReport rep;
  const Vec2 dir2{1.0, std::tan(j.theta)};
  for (std::size_t i = 0; i < j.contacts.size(); ++i) {
    // A disk (a circle, or a one-vertex polygon) by its center's capsule; any other shape by its
    // outline pieces' parallelograms (check_shaped_piece).
    const std::optional<InnerDisk> disk = as_circle(j.contacts[i].shape);
    {
      const Contact c{j.contacts[i].name, j.contacts[i].center + (disk ? disk->offset : Vec2{0.0, 0.0}), Circle{disk ? disk->radius : 0.0}};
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
          const PieceHit h = disk ? check_piece(p.p0, p.p1, inscribed_radius(c.shape), j.walls[wi], tol)
                                  : check_shaped_piece(j.contacts[i].shape, p.p0, p.p1, j.walls[wi], tol);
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
