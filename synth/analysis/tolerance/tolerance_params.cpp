#include "synth/analysis/tolerance/tolerance_params.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/distance.hpp"

namespace vj {

std::string kind_name(ToleranceKind k) {
  switch (k) {
    case ToleranceKind::position: return "position";
    case ToleranceKind::radius: return "radius";
    case ToleranceKind::offset: return "offset";
    case ToleranceKind::angle: return "angle";
  }
  return "?";
}

namespace {

// The reach margin: a tenth of the joint's size beyond each contact's radius.
constexpr double kReachMargin = 0.1;

struct Segment {
  Vec2 a, b;
};

// Contact i's center along the desired path over the window: x from lo to 0 along the first
// direction, then on along the second (thesis section 5.1).
std::vector<Segment> sweep_of(const Joint& j, const Contact& c) {
  const Interval w = j.window ? *j.window : default_window(j);
  std::vector<Segment> s;
  const Vec2 at0 = c.center;
  if (w.lo < 0.0) s.push_back({at0 + Vec2{w.lo, 0.0}, at0 + Vec2{std::min(w.hi, 0.0), 0.0}});
  if (w.hi > 0.0) {
    const double x0 = std::max(w.lo, 0.0);
    s.push_back({at0 + Vec2{x0, desired_y(j, x0)}, at0 + Vec2{w.hi, desired_y(j, w.hi)}});
  }
  return s;
}

// The part of segment ab inside the box (Liang-Barsky), as parameters [t0, t1]; false if none.
bool clip_to_box(Vec2 a, Vec2 b, Vec2 lo, Vec2 hi, double& t0, double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const Vec2 d = b - a;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x - lo.x, hi.x - a.x, a.y - lo.y, hi.y - a.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  return t0 <= t1;
}

// The signed area of a closed polygon: > 0 counter-clockwise.
double signed_area(const std::vector<Vec2>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * a;
}

// The unit normal of edge e pointing out of the material: for a plate, away from its inside;
// for a thin wall, to its left.
Vec2 outward_normal(const Wall& w, std::size_t e) {
  const Vec2 d = w.edge_end(e) - w.edge_start(e);
  const double len = norm(d);
  if (len == 0.0) return {0.0, 0.0};
  const Vec2 left = perp(d) * (1.0 / len);
  if (!w.closed) return left;
  return signed_area(w.points) > 0.0 ? left * -1.0 : left;
}

struct Line {
  Vec2 p;  // a point on it
  Vec2 u;  // unit direction
};

Vec2 project(Vec2 v, const Line& l) { return l.p + l.u * dot(v - l.p, l.u); }

}  // namespace

std::vector<WorkingFace> working_faces(const Joint& j) {
  const double margin = kReachMargin * joint_scale(j);
  std::vector<std::vector<Segment>> sweeps;
  Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
  double reach = 0.0;
  for (const Contact& c : j.contacts) {
    sweeps.push_back(sweep_of(j, c));
    reach = std::max(reach, bounding_radius(c.shape) + margin);
    for (const Segment& s : sweeps.back())
      for (Vec2 p : {s.a, s.b}) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
      }
  }
  lo = lo - Vec2{reach, reach};
  hi = hi + Vec2{reach, reach};
  std::vector<WorkingFace> out;
  for (std::size_t wi = 0; wi < j.walls.size(); ++wi) {
    const Wall& w = j.walls[wi];
    for (std::size_t e = 0; e < w.edge_count(); ++e) {
      const Vec2 a = w.edge_start(e), b = w.edge_end(e);
      if (norm(b - a) == 0.0) continue;
      bool near = false;
      for (std::size_t ci = 0; ci < j.contacts.size() && !near; ++ci)
        for (const Segment& s : sweeps[ci])
          if (segment_segment_distance(a, b, s.a, s.b).distance <= bounding_radius(j.contacts[ci].shape) + margin) near = true;
      double t0 = 0.0, t1 = 1.0;
      if (!near || !clip_to_box(a, b, lo, hi, t0, t1)) continue;
      const Vec2 p0 = a + (b - a) * t0, p1 = a + (b - a) * t1;
      out.push_back({wi, e, (p0 + p1) * 0.5, norm(p1 - p0)});
    }
  }
  return out;
}

std::vector<ToleranceParameter> tolerance_parameters(const Joint& j) {
  std::vector<ToleranceParameter> out;
  for (std::size_t ci = 0; ci < j.contacts.size(); ++ci) {
    const Contact& c = j.contacts[ci];
    for (int axis = 0; axis < 2; ++axis) {
      ToleranceParameter p;
      p.name = c.name + (axis == 0 ? ".x" : ".y");
      p.kind = ToleranceKind::position;
      p.contact = ci;
      p.axis = axis;
      p.nominal = axis == 0 ? c.center.x : c.center.y;
      p.size = std::fabs(p.nominal);
      out.push_back(p);
    }
    const double r = circle_radius(c.shape);
    if (r > 0.0) {
      ToleranceParameter p;
      p.name = c.name + ".radius";
      p.kind = ToleranceKind::radius;
      p.contact = ci;
      p.nominal = r;
      p.size = 2.0 * r;  // a pin is drawn by its diameter
      out.push_back(p);
    }
  }
  for (const WorkingFace& f : working_faces(j)) {
    const Wall& w = j.walls[f.wall];
    const Vec2 d = w.edge_end(f.face) - w.edge_start(f.face);
    const Vec2 u = d * (1.0 / norm(d));
    const std::string stem = "wall" + std::to_string(f.wall) + ".face" + std::to_string(f.face);
    ToleranceParameter off;
    off.name = stem + ".offset";
    off.kind = ToleranceKind::offset;
    off.face = f;
    off.size = std::fabs(cross(u, f.pivot));  // the face's distance from the stationary link's origin
    out.push_back(off);
    ToleranceParameter ang = off;
    ang.name = stem + ".angle";
    ang.kind = ToleranceKind::angle;
    ang.nominal = std::atan2(u.y, u.x);
    ang.size = f.length;
    out.push_back(ang);
  }
  return out;
}

Joint perturbed_joint(const Joint& j, const std::vector<ToleranceParameter>& params, const std::vector<double>& deviation) {
  if (deviation.size() != params.size()) throw std::invalid_argument("perturbed_joint: one deviation per parameter");
  Joint out = j;
  out.wall_index.reset();
  // Per wall, per edge: its offset and turn.
  std::vector<std::vector<double>> offset(j.walls.size()), turn(j.walls.size());
  std::vector<std::vector<Vec2>> pivot(j.walls.size());
  std::vector<bool> touched(j.walls.size(), false);
  for (std::size_t wi = 0; wi < j.walls.size(); ++wi) {
    offset[wi].assign(j.walls[wi].edge_count(), 0.0);
    turn[wi].assign(j.walls[wi].edge_count(), 0.0);
    pivot[wi].assign(j.walls[wi].edge_count(), Vec2{});
  }
  for (std::size_t i = 0; i < params.size(); ++i) {
    const ToleranceParameter& p = params[i];
    const double d = deviation[i];
    switch (p.kind) {
      case ToleranceKind::position:
        (p.axis == 0 ? out.contacts[p.contact].center.x : out.contacts[p.contact].center.y) += d;
        break;
      case ToleranceKind::radius:
        out.contacts[p.contact].shape = Circle{circle_radius(j.contacts[p.contact].shape) + d};
        break;
      case ToleranceKind::offset:
      case ToleranceKind::angle:
        if (d == 0.0) break;
        (p.kind == ToleranceKind::offset ? offset : turn)[p.face.wall][p.face.face] += d;
        pivot[p.face.wall][p.face.face] = p.face.pivot;
        touched[p.face.wall] = true;
        break;
    }
  }
  for (std::size_t wi = 0; wi < j.walls.size(); ++wi) {
    if (!touched[wi]) continue;
    const Wall& w = j.walls[wi];
    const std::size_t m = w.edge_count();
    std::vector<Line> line(m);
    std::vector<bool> moved(m, false);
    for (std::size_t e = 0; e < m; ++e) {
      const Vec2 a = w.edge_start(e), b = w.edge_end(e);
      const double len = norm(b - a);
      line[e] = {a, len > 0.0 ? (b - a) * (1.0 / len) : Vec2{1.0, 0.0}};
      if (offset[wi][e] == 0.0 && turn[wi][e] == 0.0) continue;
      moved[e] = true;
      // Offset along the drawn normal, then turn about the (offset) pivot.
      const Vec2 base = pivot[wi][e] + outward_normal(w, e) * offset[wi][e];
      line[e] = {base, rotate(line[e].u, turn[wi][e])};
    }
    std::vector<Vec2> pts;
    const std::size_t n = w.points.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 v = w.points[k];
      // The edges that meet at vertex k: the one ending there and the one starting there.
      const bool has_in = w.closed || k > 0, has_out = w.closed || k + 1 < n;
      const std::size_t ein = (k + m - 1) % m, eout = k % m;
      const bool in_moved = has_in && moved[ein], out_moved = has_out && eout < m && moved[eout];
      if (!in_moved && !out_moved) {
        pts.push_back(v);
        continue;
      }
      if (has_in && has_out) {
        const Line& l1 = line[ein];
        const Line& l2 = line[eout];
        const double s = cross(l1.u, l2.u);
        if (std::fabs(s) > 1e-6) {
          const double t = cross(l2.p - l1.p, l2.u) / s;
          pts.push_back(l1.p + l1.u * t);
          continue;
        }
        // Parallel neighbours: a step, one point on each.
        const Vec2 p1 = project(v, l1), p2 = project(v, l2);
        pts.push_back(p1);
        if (norm(p2 - p1) > 0.0) pts.push_back(p2);
        continue;
      }
      pts.push_back(project(v, line[has_in ? ein : eout]));
    }
    out.walls[wi].points = pts;
  }
  return out;
}

}  // namespace vj
