#include "synth/io/geometry_file.hpp"

#include "geometry/wall_piece.hpp"
#include "synth/io/number_text.hpp"

#include "geometry/collinear.hpp"

#include "geometry/angles.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "synth/io/input_error.hpp"
#include "synth/io/json_check.hpp"

namespace vj {

namespace {
constexpr double kDeg = kDegToRad;

// A coordinate or length within the limits (geometry_file.hpp), else a problem naming it.
bool within(JsonCheck& ck, const std::string& path, double v, const nlohmann::json* got) {
  if (std::fabs(v) <= kMaxCoordinate) return true;
  ck.fail(path, "a coordinate within +-1e9 (vjsynth's limit)", got);
  return false;
}

// A wall's "bulges": one per edge (points.size() for a closed wall, one less for an open one),
// each tan(sweep / 4) of the arc from point k to point k + 1 (positive: counter-clockwise), in
// [-1, 1] (at most a half circle); 0 a straight edge. Absent: every edge straight.
bool read_bulges(JsonCheck& ck, const nlohmann::json& wj, const std::string& p, Wall& wall) {
  const nlohmann::json* bj = ck.member(wj, p, "bulges", false);
  if (!bj) return true;
  const std::size_t edges = wall.edge_count();
  if (!bj->is_array() || bj->size() != edges) {
    ck.fail(p + ".bulges", "a list of " + std::to_string(edges) + " numbers, one per edge (" +
                               (wall.closed ? "as many as points: the wall is closed" : "one less than points: the wall is open") + ")",
            bj);
    return false;
  }
  std::vector<double> bulges;
  bool ok = true, any = false;
  for (std::size_t k = 0; k < bj->size(); ++k) {
    const std::string pk = p + ".bulges[" + std::to_string(k) + "]";
    const std::optional<double> b = ck.number(&(*bj)[k], pk);
    if (!b) { ok = false; continue; }
    if (!(std::fabs(*b) <= kMaxBulge)) {
      ck.fail(pk, "a bulge in [-1, 1] (tan of a quarter of the arc's sweep: at most a half circle; split a larger arc at a point)", &(*bj)[k]);
      ok = false;
      continue;
    }
    bulges.push_back(*b);
    any = any || *b != 0.0;
  }
  if (ok && any) wall.bulges = bulges;  // all straight: none kept (geometry/shapes.hpp)
  return ok;
}

// Arcs are read exactly against circles only (docs/evaluator.md, "Walls with arcs").
void refuse_shapes_against_arcs(JsonCheck& ck, const Joint& j) {
  if (!any_arcs(j.walls)) return;
  for (std::size_t i = 0; i < j.contacts.size(); ++i)
    if (!as_circle(j.contacts[i].shape))
      ck.problems.push_back("contacts[" + std::to_string(i) + "].shape: a rounded polygon against walls with arcs (a wall's \"bulges\"); "
                            "expected circles with arcs, or the walls' arcs as chords (vjsynth reads arcs exactly against circles only)");
}

void read_walls(const nlohmann::json& root, JsonCheck& ck, Joint& j) {
  const nlohmann::json* walls = ck.member(root, "", "walls", true);
  if (!walls) return;
  if (!walls->is_array() || walls->empty()) return ck.fail("walls", "a non-empty list of walls", walls);
  std::size_t total = 0;
  for (const nlohmann::json& wj : *walls)
    if (wj.is_object() && wj.contains("points") && wj["points"].is_array()) total += wj["points"].size();
  if (total > kMaxWallPoints)
    return ck.problems.push_back("walls: " + std::to_string(total) + " points in all; expected at most " +
                                 std::to_string(kMaxWallPoints) + " (vjsynth's limit)");
  for (std::size_t w = 0; w < walls->size(); ++w) {
    const std::string p = "walls[" + std::to_string(w) + "]";
    const nlohmann::json& wj = (*walls)[w];
    if (!wj.is_object()) { ck.fail(p, "an object {points, closed, bulges}", &wj); continue; }
    ck.only(wj, p, {"points", "closed", "bulges"});
    Wall wall;
    const auto closed = ck.boolean(ck.member(wj, p, "closed", true), p + ".closed");
    wall.closed = closed.value_or(false);
    const nlohmann::json* pts = ck.member(wj, p, "points", true);
    if (!pts) continue;
    const std::size_t need = wall.closed ? 3 : 2;
    if (!pts->is_array() || pts->size() < need) {
      ck.fail(p + ".points", "a list of at least " + std::to_string(need) + " points [x, y]", pts);
      continue;
    }
    bool ok = true;
    for (std::size_t k = 0; k < pts->size(); ++k) {
      const std::string pk = p + ".points[" + std::to_string(k) + "]";
      auto v = ck.point(&(*pts)[k], pk);
      if (!v) { ok = false; continue; }
      if (!within(ck, pk + "[0]", v->x, &(*pts)[k][0]) || !within(ck, pk + "[1]", v->y, &(*pts)[k][1])) { ok = false; continue; }
      if (!wall.points.empty() && v->x == wall.points.back().x && v->y == wall.points.back().y) {
        ck.problems.push_back(pk + ": repeats the previous point (a zero-length segment); expected a distinct point");
        ok = false;
      }
      wall.points.push_back(*v);
    }
    if (ok && wall.closed && wall.points.front().x == wall.points.back().x &&
        wall.points.front().y == wall.points.back().y) {
      ck.problems.push_back(p + ".points: last point repeats the first in a closed wall (a zero-length segment); "
                            "expected the outline without repeating its first point");
      ok = false;
    }
    if (ok && !read_bulges(ck, wj, p, wall)) ok = false;
    // Straight-through vertices add edges, not shape: merged when reading (geometry/collinear.hpp).
    if (ok) j.walls.push_back(merge_collinear(wall));
  }
}

void read_contacts(const nlohmann::json& root, JsonCheck& ck, Joint& j) {
  const nlohmann::json* cs = ck.member(root, "", "contacts", true);
  if (!cs) return;
  if (!cs->is_array() || cs->empty()) return ck.fail("contacts", "a non-empty list of contacts", cs);
  if (cs->size() > kMaxContacts)
    return ck.problems.push_back("contacts: " + std::to_string(cs->size()) + " contacts; expected at most " +
                                 std::to_string(kMaxContacts) + " (vjsynth's limit)");
  for (std::size_t i = 0; i < cs->size(); ++i) {
    const std::string p = "contacts[" + std::to_string(i) + "]";
    const nlohmann::json& cj = (*cs)[i];
    if (!cj.is_object()) { ck.fail(p, "an object {name, center, shape, radius}", &cj); continue; }
    ck.only(cj, p, {"name", "center", "shape", "radius", "polygon"});
    Contact c;
    auto name = ck.name(ck.member(cj, p, "name", true), p + ".name");
    auto center = ck.point(ck.member(cj, p, "center", true), p + ".center");
    // The shape: "circle" (the default: files before the field are circles) or "rounded_polygon"
    // (docs/model.md section 3: a polygon about the center, grown by `radius`).
    bool polygon_shape = false;
    if (const nlohmann::json* sj = ck.member(cj, p, "shape", false); sj && *sj != "circle") {
      if (*sj == "rounded_polygon") polygon_shape = true;
      else ck.fail(p + ".shape", "\"circle\" or \"rounded_polygon\" (the contact shapes vjsynth reads)", sj);
    }
    const nlohmann::json* rj = ck.member(cj, p, "radius", true);
    std::optional<double> radius;
    if (rj && rj->is_number() && std::isfinite(rj->get<double>()) && rj->get<double>() < 0.0)
      ck.fail(p + ".radius", "a radius >= 0", rj);
    else
      radius = ck.number(rj, p + ".radius");
    if (center && (!within(ck, p + ".center[0]", center->x, &cj["center"][0]) || !within(ck, p + ".center[1]", center->y, &cj["center"][1])))
      center.reset();
    if (radius && !within(ck, p + ".radius", *radius, rj)) radius.reset();
    const double r = radius ? *radius : 0.0;
    std::optional<RoundedPolygon> poly;
    const nlohmann::json* pj = ck.member(cj, p, "polygon", polygon_shape);
    if (pj && !polygon_shape) {
      ck.fail(p + ".polygon", "no polygon for a circle (give \"shape\": \"rounded_polygon\")", pj);
    } else if (pj && (!pj->is_array() || pj->empty() || pj->size() > static_cast<std::size_t>(kMaxPolygonVertices))) {
      ck.fail(p + ".polygon", "an array of 1 to " + std::to_string(kMaxPolygonVertices) + " vertices [x, y] about the center", pj);
    } else if (pj) {
      RoundedPolygon rp;
      bool all = true;
      for (std::size_t k = 0; k < pj->size(); ++k) {
        const std::string vp = p + ".polygon[" + std::to_string(k) + "]";
        auto v = ck.point(&(*pj)[k], vp);
        if (v && (!within(ck, vp + "[0]", v->x, &(*pj)[k][0]) || !within(ck, vp + "[1]", v->y, &(*pj)[k][1]))) v.reset();
        if (!v) { all = false; continue; }
        rp.polygon.push_back(*v);
      }
      if (all && radius) {
        rp.radius = r;
        if (const std::string why = rounded_polygon_problem(rp); !why.empty())
          ck.fail(p + ".polygon", "a simple polygon of 1 to " + std::to_string(kMaxPolygonVertices) + " vertices (" + why + ")", pj);
        else
          poly = rp;
      }
    }
    if (name && center && radius && (!polygon_shape || poly)) {
      c.name = *name;
      c.center = *center;
      c.shape = poly ? ContactShape{*poly} : ContactShape{Circle{r}};
      j.contacts.push_back(c);
    }
  }
}

}  // namespace

GeometryFile parse_geometry(const std::string& text, const std::string& source_name) {
  nlohmann::json root = parse_json_object(text, source_name, "an object {theta_deg, walls, contacts}");
  JsonCheck ck;
  GeometryFile g;
  ck.only(root, "", {"theta_deg", "walls", "contacts", "window", "units", "generator"});
  const nlohmann::json* th = ck.member(root, "", "theta_deg", true);
  if (auto t = ck.number(th, "theta_deg")) {
    if (!(*t > 0.0 && *t < 90.0)) ck.fail("theta_deg", "an angle in (0, 90) degrees", th);
    g.joint.theta = *t * kDeg;
  }
  read_walls(root, ck, g.joint);
  read_contacts(root, ck, g.joint);
  refuse_shapes_against_arcs(ck, g.joint);
  if (const nlohmann::json* w = ck.member(root, "", "window", false)) {
    auto v = ck.point(w, "window");
    if (v && (!within(ck, "window[0]", v->x, &(*w)[0]) || !within(ck, "window[1]", v->y, &(*w)[1]))) v.reset();
    if (v && !(v->x < v->y)) ck.fail("window", "[lo, hi] with lo < hi", w);
    else if (v) g.joint.window = Interval{v->x, v->y};
  }
  if (const nlohmann::json* u = ck.member(root, "", "units", false)) {
    const nlohmann::json* l = u->is_object() ? ck.member(*u, "units", "length", true) : nullptr;
    const auto& known = length_units();
    if (u->is_object()) ck.only(*u, "units", {"length"});
    if (!u->is_object()) ck.fail("units", "an object {\"length\": \"mm\"}", u);
    else if (l && (!l->is_string() || std::find(known.begin(), known.end(), l->get<std::string>()) == known.end()))
      ck.fail("units.length", "one of \"mm\", \"cm\", \"m\", \"in\"", l);
    else if (l) g.length_unit = l->get<std::string>();
  }
  if (const nlohmann::json* gen = ck.member(root, "", "generator", false)) {
    // Kept as is, but the two fields drawings and reports read must be what they say.
    const nlohmann::json* type = gen->is_object() && gen->contains("type") ? &(*gen)["type"] : nullptr;
    const nlohmann::json* var = gen->is_object() && gen->contains("variation") ? &(*gen)["variation"] : nullptr;
    if (!gen->is_object()) ck.fail("generator", "an object", gen);
    else if (type && !type->is_string()) ck.fail("generator.type", "a joint type's name, a string", type);
    else if (var && !(var->is_number_integer() && var->get<long long>() >= 1 && var->get<long long>() <= 1000))
      ck.fail("generator.variation", "a variation number, a whole number from 1", var);
    else g.generator = *gen;
  }
  ck.throw_if_any(source_name);
  return g;
}

const std::vector<std::string>& length_units() {
  static const std::vector<std::string> u = {"mm", "cm", "m", "in"};
  return u;
}

GeometryFile read_geometry_file(const std::string& path) { return parse_geometry(read_input_file(path), path); }

nlohmann::json geometry_to_json(const GeometryFile& g) {
  using nlohmann::json;
  json out;
  out["theta_deg"] = degrees_shown(g.joint.theta);  // no 76.00000000000001
  json walls = json::array();
  for (const Wall& w : g.joint.walls) {
    json pts = json::array();
    for (Vec2 p : w.points) pts.push_back({p.x, p.y});
    json wj = {{"points", pts}, {"closed", w.closed}};
    if (w.has_arcs()) wj["bulges"] = w.bulges;
    walls.push_back(wj);
  }
  out["walls"] = walls;
  json cs = json::array();
  for (const Contact& c : g.joint.contacts) {
    json cj = {{"name", c.name}, {"center", {c.center.x, c.center.y}}, {"shape", shape_kind(c.shape)},
               {"radius", piece_radius(c.shape)}};
    if (const RoundedPolygon* rp = std::get_if<RoundedPolygon>(&c.shape)) {
      json pts = json::array();
      for (Vec2 v : rp->polygon) pts.push_back({v.x, v.y});
      cj["polygon"] = pts;
    }
    cs.push_back(cj);
  }
  out["contacts"] = cs;
  if (g.joint.window) out["window"] = {g.joint.window->lo, g.joint.window->hi};
  if (!g.length_unit.empty()) out["units"] = {{"length", g.length_unit}};
  if (!g.generator.is_null()) out["generator"] = g.generator;
  tidy_zeros(out);
  return out;
}

}  // namespace vj
