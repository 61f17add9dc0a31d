// Detailed profiles of A.2's joint for the walls' broad phase (issue 26, item 4): its plates with
// their corners filleted and flattened, or a channel wall made wavy, as a CAD drawing gives them.
// Shared by the tests and the benchmark.
#pragma once
#include <cmath>
#include <utility>
#include <vector>

#include "cad/curve_arcs.hpp"
#include "cad/curve_flatten.hpp"
#include "geometry/angles.hpp"
#include "geometry/clip.hpp"
#include "objectives/joint.hpp"
#include "synth/joints/p2p2.hpp"

namespace vj::test {

// A closed polygon with every corner inside `box` (by 3 rho) filleted, as a CAD polyline: each such
// corner becomes the arc of radius rho tangent to both edges, from the tangent point on the
// incoming edge (its bulge tan(turn / 4), turn the signed exterior angle) to the one on the
// outgoing edge (bulge 0).
inline std::vector<std::pair<Vec2, double>> filleted_bulges(const std::vector<Vec2>& p, double rho, const Box& box) {
  std::vector<std::pair<Vec2, double>> out;
  const std::size_t n = p.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 prev = p[(k + n - 1) % n], v = p[k], next = p[(k + 1) % n];
    const Vec2 d1 = v - prev, d2 = next - v;
    const double turn = std::atan2(cross(d1, d2), dot(d1, d2)), t = rho * std::tan(0.5 * std::fabs(turn));
    const bool inside = v.x > box.x.lo + 3 * rho && v.x < box.x.hi - 3 * rho && v.y > box.y.lo + 3 * rho && v.y < box.y.hi - 3 * rho;
    if (!inside || t > 0.4 * std::min(norm(d1), norm(d2)) || turn == 0.0) {
      out.push_back({v, 0.0});
      continue;
    }
    out.push_back({v - (t / norm(d1)) * d1, std::tan(turn / 4.0)});
    out.push_back({v + (t / norm(d2)) * d2, 0.0});
  }
  return out;
}

// The same polygon with its fillets flattened to chords within chord_tol (cad/curve_flatten.hpp).
inline std::vector<Vec2> filleted_polygon(const std::vector<Vec2>& p, double rho, const Box& box, double chord_tol) {
  const std::vector<std::pair<Vec2, double>> v = filleted_bulges(p, rho, box);
  std::vector<Vec2> out;
  for (std::size_t k = 0; k < v.size(); ++k) {
    out.push_back(v[k].first);
    if (v[k].second == 0.0) continue;
    // The arc from v[k] to v[k + 1]: its center rho from both, toward the side it turns.
    const Vec2 a = v[k].first, b = v[(k + 1) % v.size()].first;
    const double turn = 4.0 * std::atan(v[k].second), chord = norm(b - a);
    const Vec2 mid = 0.5 * (a + b), left = (1.0 / chord) * perp(b - a);
    const Vec2 c = mid + (0.5 * chord / std::tan(0.5 * turn)) * left, ra = a - c;
    const std::vector<Vec2> arc = flatten_arc(c, rho, std::atan2(ra.y, ra.x), turn, chord_tol);
    out.insert(out.end(), arc.begin() + 1, arc.end() - 1);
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

namespace vj::test {
// A.2's plates as filleted_a2 gives them, each fillet one true arc (a bulge, geometry/shapes.hpp)
// rather than chords.
inline Joint filleted_a2_arcs(double rho) {
  Joint j = make_p2p2(a2_params()).joint;
  const Box box{{-3, 3}, {-2, 6}};
  for (Wall& w : j.walls) {
    const std::vector<std::pair<Vec2, double>> v = filleted_bulges(clip_polygon(w.points, box), rho, box);
    w.points.clear();
    w.bulges.clear();
    for (const auto& [p, b] : v) {
      w.points.push_back(p);
      w.bulges.push_back(b);
    }
  }
  return j;
}
}  // namespace vj::test

namespace vj::test {
// A.2's plates with every corner inside the box (by 3 t) rounded by a parabolic fillet, as a CAD
// program draws a smooth corner with a spline: the quadratic from the point t before the corner
// to the point t after it, with the corner as its control point; the fillets read as certified
// arcs (cad/curve_arcs.hpp) or chords (cad/curve_flatten.hpp) within tol.
inline Joint spline_filleted_a2(double t, double tol, bool arcs) {
  Joint j = make_p2p2(a2_params()).joint;
  const Box box{{-3, 3}, {-2, 6}};
  for (Wall& w : j.walls) {
    const std::vector<Vec2> p = clip_polygon(w.points, box);
    const std::size_t n = p.size();
    w.points.clear();
    w.bulges.clear();
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 prev = p[(k + n - 1) % n], v = p[k], next = p[(k + 1) % n];
      const Vec2 d1 = v - prev, d2 = next - v;
      const bool round = v.x > box.x.lo + 3 * t && v.x < box.x.hi - 3 * t && v.y > box.y.lo + 3 * t && v.y < box.y.hi - 3 * t &&
                         t < 0.4 * std::min(norm(d1), norm(d2)) && cross(d1, d2) != 0.0;
      if (!round) {
        w.points.push_back(v);
        w.bulges.push_back(0.0);
        continue;
      }
      const Spline s{2, {0, 0, 0, 1, 1, 1}, {v - (t / norm(d1)) * d1, v, v + (t / norm(d2)) * d2}, {}};
      if (arcs) {
        const ArcCurve a = spline_as_arcs(s, tol, 1000000);
        w.points.insert(w.points.end(), a.points.begin(), a.points.end() - 1);
        w.bulges.insert(w.bulges.end(), a.bulges.begin(), a.bulges.end());
      } else {
        const FlatCurve f = flatten_spline(s, tol, 1000000);
        w.points.insert(w.points.end(), f.points.begin(), f.points.end() - 1);
        w.bulges.insert(w.bulges.end(), f.points.size() - 1, 0.0);
      }
      w.points.push_back(s.control.back());  // the fillet's end, where the straight edge starts
      w.bulges.push_back(0.0);
    }
  }
  return j;
}
}  // namespace vj::test
