#include "cad/joint_dimensions.hpp"

#include "geometry/wall_piece.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <tuple>
#include <utility>

#include "geometry/distance.hpp"

namespace vj {

namespace {
struct WallEdge {
  std::size_t wall = 0, edge = 0;
  bool operator<(const WallEdge& o) const { return std::tie(wall, edge) < std::tie(o.wall, o.edge); }
};

// The first t > 0 at which p + t n meets segment ab, or infinity.
double ray_hits_segment(Vec2 p, Vec2 n, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double den = cross(n, d);
  if (den == 0.0) return std::numeric_limits<double>::infinity();  // parallel: no single crossing
  const double t = cross(a - p, d) / den, s = cross(a - p, n) / den;
  return t > 0.0 && s >= 0.0 && s <= 1.0 ? t : std::numeric_limits<double>::infinity();
}

bool parallel(Vec2 d, Vec2 e) { return std::fabs(cross(d, e)) <= 1e-9 * norm(d) * norm(e); }
}  // namespace

std::vector<JointDimension> joint_dimensions(const Joint& j, double reach) {
  std::vector<JointDimension> out;
  std::set<std::pair<WallEdge, WallEdge>> measured;  // each channel once
  for (const Contact& c : j.contacts) {
    const double r = circle_radius(c.shape);
    if (!(r > 0.0)) continue;  // a point contact has neither diameter nor a side to measure from
    // The edges with the center's foot inside them, nearest first.
    std::vector<std::pair<double, WallEdge>> feet;
    for (std::size_t w = 0; w < j.walls.size(); ++w)
      for (std::size_t e = 0; e < j.walls[w].edge_count(); ++e) {
        if (!j.walls[w].piece(e).straight()) continue;  // a channel is measured from a straight side
        const PointSegmentResult q = point_segment_distance(c.center, j.walls[w].edge_start(e), j.walls[w].edge_end(e));
        if (q.t > 0.0 && q.t < 1.0 && q.distance > 0.0 && q.distance <= reach) feet.push_back({q.distance, {w, e}});
      }
    std::sort(feet.begin(), feet.end(), [](const auto& p, const auto& q) { return p.first < q.first; });
    // The first of them whose normal through the center meets, first, a parallel wall: a channel.
    bool found = false;
    JointDimension width{JointDimension::Kind::channel_width, c.name, {}, {}, 0.0};
    for (const auto& [dist, ref] : feet) {
      const Wall& wn = j.walls[ref.wall];
      const Vec2 a = wn.edge_start(ref.edge), d = wn.edge_end(ref.edge) - a;
      const Vec2 foot = a + (dot(c.center - a, d) / dot(d, d)) * d;
      const Vec2 n = (1.0 / dist) * (c.center - foot);
      double t = std::numeric_limits<double>::infinity();
      WallEdge far{};
      for (std::size_t w = 0; w < j.walls.size(); ++w)
        for (std::size_t e = 0; e < j.walls[w].edge_count(); ++e) {
          const WallPiece piece = j.walls[w].piece(e);
          double te = std::numeric_limits<double>::infinity();
          if (piece.straight()) {
            te = ray_hits_segment(c.center, n, piece.a, piece.b);
          } else {  // an arc: where the ray, out to the reach, first meets it (then no parallel side)
            std::vector<SegmentMeet> meets;
            segment_meets_arc(c.center, c.center + reach * n, piece, meets);
            for (const SegmentMeet& m : meets) te = std::min(te, m.s * reach);
          }
          if (te < t) { t = te; far = {w, e}; }
        }
      if (!(t <= reach)) continue;
      const Wall& wf = j.walls[far.wall];
      if (!wf.piece(far.edge).straight() || !parallel(d, wf.edge_end(far.edge) - wf.edge_start(far.edge))) continue;
      found = measured.insert({std::min(ref, far), std::max(ref, far)}).second;
      width.a = foot;
      width.b = c.center + t * n;
      width.value = norm(width.b - width.a);
      break;
    }
    // The diameter drawn along the channel (across the width line) where there is one, so the two
    // do not overlap; else horizontally.
    Vec2 along{1.0, 0.0};
    if (width.value > 0.0) along = (1.0 / width.value) * perp(width.b - width.a);
    out.push_back({JointDimension::Kind::pin_diameter, c.name, c.center - r * along, c.center + r * along, 2.0 * r});
    if (found) out.push_back(width);
  }
  return out;
}

}  // namespace vj
