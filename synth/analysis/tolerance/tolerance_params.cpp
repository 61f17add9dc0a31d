#include "synth/analysis/tolerance/tolerance_params.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/distance.hpp"
#include "geometry/face_moves.hpp"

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
      // A face is a straight edge with straight neighbours: moving it along its normal moves its
      // ends, which an arc beside it would not follow (docs/tolerance.md).
      if (w.has_arcs() && (w.edge_bulge(e) != 0.0 || w.edge_bulge((e + w.edge_count() - 1) % w.edge_count()) != 0.0 ||
                           w.edge_bulge((e + 1) % w.edge_count()) != 0.0))
        continue;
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
    const double r = piece_radius(c.shape);  // a circle's radius, or a rounded polygon's rounding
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
  std::vector<std::vector<FaceMove>> moves(j.walls.size());
  for (std::size_t i = 0; i < params.size(); ++i) {
    const ToleranceParameter& p = params[i];
    const double d = deviation[i];
    switch (p.kind) {
      case ToleranceKind::position:
        (p.axis == 0 ? out.contacts[p.contact].center.x : out.contacts[p.contact].center.y) += d;
        break;
      case ToleranceKind::radius:
        if (const std::optional<ContactShape> grown = offset_shape(j.contacts[p.contact].shape, d)) out.contacts[p.contact].shape = *grown;
        else out.contacts[p.contact].shape = Circle{0.0};  // a band wider than the rounding: refused before any work
        break;
      case ToleranceKind::offset:
      case ToleranceKind::angle: {
        FaceMove f;
        f.edge = p.face.face;
        f.pivot = p.face.pivot;
        (p.kind == ToleranceKind::offset ? f.offset : f.turn) = d;
        moves[p.face.wall].push_back(f);
        break;
      }
    }
  }
  for (std::size_t wi = 0; wi < j.walls.size(); ++wi)
    if (!moves[wi].empty()) out.walls[wi] = moved_faces(j.walls[wi], moves[wi]);
  return out;
}

}  // namespace vj
