// Detailed profiles of A.2's joint for the walls' broad phase (issue 26, item 4): its plates with
// their corners filleted and flattened, or a channel wall made wavy, as a CAD drawing gives them.
// Shared by the tests and the benchmark.
#pragma once
#include <cmath>
#include <vector>

#include "cad/curve_flatten.hpp"
#include "geometry/angles.hpp"
#include "geometry/clip.hpp"
#include "objectives/joint.hpp"
#include "synth/joints/p2p2.hpp"

namespace vj::test {

// A closed polygon with every corner inside `box` (by 3 rho) replaced by the arc of radius rho
// tangent to both edges, flattened to chords within chord_tol (cad/curve_flatten.hpp).
inline std::vector<Vec2> filleted_polygon(const std::vector<Vec2>& p, double rho, const Box& box, double chord_tol) {
  std::vector<Vec2> out;
  const std::size_t n = p.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 prev = p[(k + n - 1) % n], v = p[k], next = p[(k + 1) % n];
    const Vec2 d1 = v - prev, d2 = next - v;
    const double turn = std::atan2(cross(d1, d2), dot(d1, d2)), t = rho * std::tan(0.5 * std::fabs(turn));
    const bool inside = v.x > box.x.lo + 3 * rho && v.x < box.x.hi - 3 * rho && v.y > box.y.lo + 3 * rho && v.y < box.y.hi - 3 * rho;
    if (!inside || t > 0.4 * std::min(norm(d1), norm(d2)) || turn == 0.0) {
      out.push_back(v);
      continue;
    }
    // The arc from the tangent point on the incoming edge to the one on the outgoing edge, about
    // the center rho from both, turning as the outline turns.
    const Vec2 t1 = v - (t / norm(d1)) * d1;
    const Vec2 n1 = (turn > 0 ? 1.0 : -1.0) * (1.0 / norm(d1)) * perp(d1);  // toward the center
    const Vec2 c = t1 + rho * n1, r1 = t1 - c;
    const std::vector<Vec2> arc = flatten_arc(c, rho, std::atan2(r1.y, r1.x), turn, chord_tol);
    out.insert(out.end(), arc.begin(), arc.end());
  }
  return out;
}

// A.2's joint, its plates clipped to the region around the joint and every corner there filleted.
inline Joint filleted_a2(double rho, double chord_tol) {
  Joint j = make_p2p2(a2_params()).joint;
  const Box box{{-3, 3}, {-2, 6}};
  for (Wall& w : j.walls) w.points = filleted_polygon(clip_polygon(w.points, box), rho, box, chord_tol);
  return j;
}

// A.2's joint with its lower plate's channel wall (y = -0.6) made wavy where the pins run: n
// points from x = -1.5 to just short of the corner, dipping up to 0.002 into the material.
inline Joint wavy_a2(int n) {
  Joint j = make_p2p2(a2_params()).joint;
  for (Wall& w : j.walls) {
    if (w.points.size() != 6) continue;  // the lower plate: its first edge is y = -0.6 from far left to the corner
    const Vec2 a = w.points[0], b = w.points[1];
    std::vector<Vec2> wavy{a};
    const double x0 = -1.5, x1 = b.x - 0.05;
    for (int k = 0; k < n; ++k)
      wavy.push_back({x0 + (x1 - x0) * k / (n - 1), a.y - 0.001 * (1.0 - std::cos(2.0 * kPi * k / 7.0))});
    wavy.insert(wavy.end(), w.points.begin() + 1, w.points.end());
    w.points = wavy;
  }
  return j;
}

// A.2's joint and a wavy thin wall of n points far above it (y = 5), where no pin goes.
inline Joint a2_with_far_detail(int n) {
  Joint j = make_p2p2(a2_params()).joint;
  Wall far{{}, false};
  for (int k = 0; k < n; ++k) far.points.push_back({-3.0 + 6.0 * k / (n - 1), 5.0 + 0.001 * std::sin(k)});
  j.walls.push_back(far);
  return j;
}

}  // namespace vj::test
