#include "synth/joints/contact_shapes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "geometry/angles.hpp"
#include "geometry/distance.hpp"
#include "geometry/face_moves.hpp"
#include "synth/io/input_error.hpp"

namespace vj {

namespace {

// "k=v,k=v" into pairs; false on a malformed part.
bool key_values(const std::string& s, std::vector<std::pair<std::string, double>>& out) {
  std::stringstream ss(s);
  std::string part;
  while (std::getline(ss, part, ',')) {
    const auto eq = part.find('=');
    if (eq == std::string::npos) return false;
    char* end = nullptr;
    const std::string v = part.substr(eq + 1);
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || *end != '\0' || !std::isfinite(x)) return false;
    out.push_back({part.substr(0, eq), x});
  }
  return true;
}


}  // namespace

std::vector<Vec2> shape_polygon_request(const std::string& text, std::string& problem) {
  problem.clear();
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon), rest = colon == std::string::npos ? "" : text.substr(colon + 1);
  if (kind == "circle" && rest.empty()) return {};
  if (kind == "polygon") {
    std::vector<Vec2> pts;
    std::stringstream ss(rest);
    std::string v;
    while (std::getline(ss, v, ';')) {
      double x = 0.0, y = 0.0;
      char comma = 0, extra = 0;
      std::stringstream vs(v);
      if (!(vs >> x >> comma >> y) || comma != ',' || (vs >> extra) || !std::isfinite(x) || !std::isfinite(y)) {
        problem = "a vertex \"" + v + "\" is not X,Y";
        return {};
      }
      pts.push_back({x, y});
    }
    if (pts.empty()) problem = "a polygon needs its vertices: polygon:X1,Y1;X2,Y2;...";
    return pts;
  }
  std::vector<std::pair<std::string, double>> kv;
  if (!key_values(rest, kv)) {
    problem = "expected " + kind + ":KEY=NUMBER[,KEY=NUMBER]";
    return {};
  }
  double size = -1.0, angle = 0.0;
  const char* size_key = kind == "capsule" ? "length" : "size";
  for (const auto& [k, v] : kv) {
    if (k == size_key) size = v;
    else if (k == "angle") angle = v;
    else {
      problem = "unknown key \"" + k + "\" (" + kind + " takes " + size_key + " and angle)";
      return {};
    }
  }
  if (kind != "capsule" && kind != "triangle" && kind != "square" && kind != "crescent") {
    problem = "expected circle, capsule:length=L[,angle=DEG], triangle:size=S[,angle=DEG], square:size=S[,angle=DEG], crescent:size=S[,angle=DEG] or polygon:X1,Y1;X2,Y2;...";
    return {};
  }
  if (!(size > 0.0 && size <= 1e6)) {
    problem = std::string(kind) + " needs " + size_key + " > 0 (at most 1e6)";
    return {};
  }
  return shape_family_polygon(kind, size, angle);
}

GeometryFile with_contact_shapes(const GeometryFile& circles, const std::vector<std::vector<Vec2>>& polygons,
                                 const std::vector<double>& roundings, std::vector<double> plays) {
  GeometryFile g = circles;
  Joint& j = g.joint;
  std::vector<double> bounding;  // each circle's radius, which holds its shape
  for (const Contact& c : circles.joint.contacts) bounding.push_back(circle_radius(c.shape));
  for (std::size_t k = 0; k < j.contacts.size() && k < polygons.size() && k < roundings.size(); ++k)
    j.contacts[k].shape = polygons[k].empty() ? ContactShape{Circle{roundings[k]}} : ContactShape{RoundedPolygon{polygons[k], roundings[k]}};
  // The faces each contact touches on its way (at its circle's radius plus a play, within 1e-9 of
  // the joint's size), found along the desired path over the window.
  const Interval win = j.window ? *j.window : default_window(j);
  const double eps = 1e-9 * joint_scale(j);
  // Each contact's center along the desired path, at 401 places, and the path's two straight
  // pieces (channel 1 to the transition, channel 2 after it): a face farther from both than the
  // circle's radius plus the largest play is touched nowhere, and needs no sampling.
  const double widest = plays.empty() ? 0.0 : *std::max_element(plays.begin(), plays.end());
  std::vector<std::vector<Vec2>> path(j.contacts.size());
  std::vector<std::array<Vec2, 3>> corners(j.contacts.size());
  for (std::size_t k = 0; k < j.contacts.size(); ++k) {
    for (int s = 0; s <= 400; ++s) {
      const double x = win.lo + win.width() * s / 400.0;
      path[k].push_back(contact_world(j.contacts[k], Pose{x, desired_y(j, x), 0.0}));
    }
    const double mid = std::clamp(0.0, win.lo, win.hi);
    corners[k] = {contact_world(j.contacts[k], Pose{win.lo, desired_y(j, win.lo), 0.0}), contact_world(j.contacts[k], Pose{mid, desired_y(j, mid), 0.0}),
                  contact_world(j.contacts[k], Pose{win.hi, desired_y(j, win.hi), 0.0})};
  }
  for (Wall& w : j.walls) {
    std::vector<FaceMove> moves;
    for (std::size_t e = 0; e < w.edge_count(); ++e) {
      const Vec2 a = w.edge_start(e), b = w.edge_end(e), n = outward_normal(w, e);
      if (norm(n) == 0.0) continue;
      double offset = kInf;
      for (std::size_t k = 0; k < j.contacts.size(); ++k) {
        const Contact& c = j.contacts[k];
        const double nearest = std::min(segment_segment_distance(corners[k][0], corners[k][1], a, b).distance,
                                        segment_segment_distance(corners[k][1], corners[k][2], a, b).distance);
        if (nearest > bounding[k] + widest + eps) continue;
        bool touches = false;
        for (int s = 0; s <= 400 && !touches; ++s) {
          const PointSegmentResult r = point_segment_distance(path[k][static_cast<std::size_t>(s)], a, b);
          for (double play : plays) touches = touches || (r.t > 0.0 && r.t < 1.0 && std::fabs(r.distance - bounding[k] - play) <= eps);
        }
        if (touches) offset = std::min(offset, bounding[k] - support_distance(c.shape, 0.0, -1.0 * n));
      }
      if (std::isfinite(offset) && offset > 0.0) moves.push_back({e, offset, 0.0, a});
    }
    if (!moves.empty()) w = moved_faces(w, moves);
  }
  j.wall_index.reset();
  if (g.generator.contains("parameters")) {
    nlohmann::json shapes = nlohmann::json::array();
    for (const Contact& c : j.contacts) shapes.push_back(shape_kind(c.shape));
    nlohmann::json& q = g.generator["parameters"];
    q["contact_shapes"] = shapes;
    if (!roundings.empty()) q["radius"] = *std::max_element(roundings.begin(), roundings.end());
    if (q.contains("radii")) q["radii"] = roundings;
  }
  return g;
}

GeometryFile make_shaped_joint(const std::string& type, int variation, JointParams p, const std::vector<std::string>& shapes,
                               FieldStyle style) {
  auto field = [&](std::size_t k) { return style == FieldStyle::cli ? std::string("--shape") : "shapes[" + std::to_string(k) + "]"; };
  std::vector<std::string> problems;
  GeometryFile g;
  // Each text's polygon, for every contact or the one named.
  std::vector<std::pair<std::string, std::vector<Vec2>>> asked;  // ("" for all, polygon)
  double extent = 0.0;
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const std::string& text = shapes[k];
    const auto eq = text.find('='), colon = text.find(':');
    const bool named = eq != std::string::npos && (colon == std::string::npos || eq < colon);
    std::string problem;
    std::vector<Vec2> poly = shape_polygon_request(named ? text.substr(eq + 1) : text, problem);
    if (problem.empty() && !poly.empty()) {
      const std::string why = rounded_polygon_problem(RoundedPolygon{poly, p.radius});
      if (!why.empty()) problem = "not a shape: " + why;
    }
    if (!problem.empty()) {
      problems.push_back(field(k) + " " + text + ": " + problem);
      continue;
    }
    extent = std::max(extent, bounding_radius(RoundedPolygon{poly, 0.0}));
    asked.push_back({named ? text.substr(0, eq) : "", poly});
  }
  if (!problems.empty()) throw InputError(problems);
  const double rounding = p.radius;
  if (!asked.empty()) p.radius += extent;  // circles that hold every shape
  g = make_checked_joint(type, variation, p, style);
  if (!asked.empty()) {
    std::vector<std::vector<Vec2>> polys(g.joint.contacts.size());
    for (std::size_t k = 0; k < asked.size(); ++k) {
      const auto& [name, poly] = asked[k];
      bool found = name.empty();
      for (std::size_t i = 0; i < g.joint.contacts.size(); ++i)
        if (name.empty() || g.joint.contacts[i].name == name) {
          polys[i] = poly;
          found = true;
        }
      if (!found) {
        std::string names;
        for (const Contact& c : g.joint.contacts) names += (names.empty() ? "" : ", ") + c.name;
        problems.push_back(field(k) + " " + name + "=...: no contact of the joint is named \"" + name + "\" (its contacts: " + names + ")");
      }
    }
    if (!problems.empty()) throw InputError(problems);
    g = with_contact_shapes(g, polys, std::vector<double>(polys.size(), rounding), {p.clearance, p.clearance2.value_or(p.clearance)});
  }
  return g;
}

}  // namespace vj
