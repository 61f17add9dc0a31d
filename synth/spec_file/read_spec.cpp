#include "synth/spec_file/read_spec.hpp"
#include "geometry/angles.hpp"
#include "geometry/contact_shape.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "synth/io/input_error.hpp"
#include "synth/io/json_check.hpp"
#include "synth/joints/registry.hpp"
#include "synth/optimize/optimizer.hpp"

namespace vj {

namespace {

// "a, b, c", each name in quotes when `quote`.
std::string join(const std::vector<std::string>& names, bool quote = false) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + (quote ? "\"" + n + "\"" : n);
  return s;
}

// The joint types a spec may ask for: the registry's synthesizable families, quoted.
std::string type_names() {
  std::vector<std::string> names;
  for (const JointFamily* f : synthesizable_families()) names.push_back(f->name);
  return join(names, true);
}
using nlohmann::json;

// The spec's limits (README, "Limits"): lengths from 1 micrometre to 100 m, angles from 1 to 89
// degrees. Outside them the generators' walls run to lengths a double (and a CAD file) cannot hold
// with the joint's detail, so the spec is refused before any work.
constexpr double kMinLength = kMinSpecLength, kMaxLength = kMaxSpecLength;  // [mm]
constexpr double kMinThetaDeg = kMinSpecThetaDeg, kMaxThetaDeg = kMaxSpecThetaDeg;
const char* const kLengthWords = "a length from 0.001 to 100000 [mm]";

// A number in (lo, hi) (open) or [lo, hi]: a problem otherwise.
std::optional<double> number_in(JsonCheck& ck, const json* v, const std::string& path, double lo, double hi,
                                bool open_lo, const std::string& expected) {
  auto x = ck.number(v, path);
  if (!x) return std::nullopt;
  if ((open_lo ? !(*x > lo) : !(*x >= lo)) || !(*x <= hi)) {
    ck.fail(path, expected, v);
    return std::nullopt;
  }
  return x;
}

// A fixed positive length or {"min": a, "max": b}.
Range range(JsonCheck& ck, const json& root, const std::string& path, const char* key) {
  Range r;
  const json* v = ck.member(root, path, key, true);
  const std::string p = path.empty() ? key : path + "." + key;
  if (!v) return r;
  if (v->is_number()) {
    if (auto x = number_in(ck, v, p, kMinLength, kMaxLength, false, kLengthWords)) r.lo = r.hi = *x;
    return r;
  }
  if (!v->is_object()) {
    ck.fail(p, "a length [mm] or {\"min\": ..., \"max\": ...}", v);
    return r;
  }
  ck.only(*v, p, {"min", "max"});
  auto lo = number_in(ck, ck.member(*v, p, "min", true), p + ".min", kMinLength, kMaxLength, false, kLengthWords);
  auto hi = number_in(ck, ck.member(*v, p, "max", true), p + ".max", kMinLength, kMaxLength, false, kLengthWords);
  if (lo && hi) {
    if (*lo > *hi) ck.fail(p, "min <= max", v);
    r = {*lo, *hi};
  }
  return r;
}

// A coordinate about a contact's center [mm], fixed or {"min": a, "max": b}, within +-100,000 mm.
Range coordinate(JsonCheck& ck, const json* v, const std::string& p) {
  Range r;
  const char* words = "a coordinate from -100000 to 100000 [mm], or {\"min\": ..., \"max\": ...}";
  if (!v) return r;
  if (v->is_number()) {
    if (auto x = number_in(ck, v, p, -kMaxLength, kMaxLength, false, words)) r.lo = r.hi = *x;
    return r;
  }
  if (!v->is_object()) {
    ck.fail(p, words, v);
    return r;
  }
  ck.only(*v, p, {"min", "max"});
  auto lo = number_in(ck, ck.member(*v, p, "min", true), p + ".min", -kMaxLength, kMaxLength, false, words);
  auto hi = number_in(ck, ck.member(*v, p, "max", true), p + ".max", -kMaxLength, kMaxLength, false, words);
  if (lo && hi) {
    if (*lo > *hi) ck.fail(p, "min <= max", v);
    r = {*lo, *hi};
  }
  return r;
}

// One contact's shape (synth/spec/spec.hpp, ContactShapeSpec) at `p`.
ContactShapeSpec shape_spec(JsonCheck& ck, const json& v, const std::string& p) {
  ContactShapeSpec c;
  if (!v.is_object()) {
    ck.fail(p, "an object {kind, size, angle_deg} or {kind: \"polygon\", vertices, angle_deg}", &v);
    return c;
  }
  ck.only(v, p, {"kind", "size", "angle_deg", "vertices"});
  const json* k = ck.member(v, p, "kind", true);
  const std::vector<std::string> kinds = {"circle", "capsule", "triangle", "square", "crescent", "polygon"};
  if (k && (!k->is_string() || std::find(kinds.begin(), kinds.end(), k->get<std::string>()) == kinds.end()))
    ck.fail(p + ".kind", "\"circle\", \"capsule\", \"triangle\", \"square\", \"crescent\" or \"polygon\"", k);
  else if (k)
    c.kind = k->get<std::string>();
  if (c.kind == "circle") {
    if (v.contains("size") || v.contains("angle_deg") || v.contains("vertices"))
      ck.fail(p, "no size, angle or vertices for circles (their size is the radius)", &v);
    return c;
  }
  if (const json* a = ck.member(v, p, "angle_deg", false))
    c.angle_deg = number_in(ck, a, p + ".angle_deg", -360.0, 360.0, false, "an angle from -360 to 360 [deg]").value_or(0.0);
  if (c.kind != "polygon") {
    if (v.contains("vertices")) ck.fail(p + ".vertices", "vertices for kind \"polygon\" only (a " + c.kind + " has a size)", &v["vertices"]);
    c.size = range(ck, v, p, "size");
    return c;
  }
  if (v.contains("size")) ck.fail(p + ".size", "no size for a polygon (its vertices are its size)", &v["size"]);
  const json* vs = ck.member(v, p, "vertices", true);
  if (!vs) return c;
  if (!vs->is_array() || vs->empty() || vs->size() > static_cast<std::size_t>(kMaxPolygonVertices)) {
    ck.fail(p + ".vertices", "a list of 1 to " + std::to_string(kMaxPolygonVertices) + " vertices [x, y]", vs);
    return c;
  }
  for (std::size_t i = 0; i < vs->size(); ++i) {
    const json& xy = (*vs)[i];
    const std::string q = p + ".vertices[" + std::to_string(i) + "]";
    if (!xy.is_array() || xy.size() != 2) {
      ck.fail(q, "[x, y], each a coordinate [mm] or {\"min\": ..., \"max\": ...}", &xy);
      continue;
    }
    c.vertices.push_back({coordinate(ck, &xy[0], q + "[0]"), coordinate(ck, &xy[1], q + "[1]")});
  }
  // The polygon the search starts from, every vertex at its ranges' midpoints, must be a shape.
  if (c.vertices.size() == vs->size()) {
    RoundedPolygon start;
    for (const auto& xy : c.vertices) start.polygon.push_back({0.5 * (xy[0].lo + xy[0].hi), 0.5 * (xy[1].lo + xy[1].hi)});
    const std::string why = rounded_polygon_problem(start);
    if (!why.empty()) ck.fail(p + ".vertices", "a simple polygon at its ranges' midpoints (it is not: " + why + ")", vs);
  }
  return c;
}

Material material(JsonCheck& ck, const json& root, const std::string& path, bool pin) {
  Material m;
  const json* v = ck.member(root, "materials", pin ? "pin" : "link", true);
  if (!v) return m;
  if (!v->is_object()) {
    ck.fail(path, "an object {E, nu, allowable_pressure" + std::string(pin ? ", allowable_shear}" : "}"), v);
    return m;
  }
  ck.only(*v, path, pin ? std::vector<std::string>{"E", "nu", "allowable_pressure", "allowable_shear"}
                     : std::vector<std::string>{"E", "nu", "allowable_pressure"});
  m.E = number_in(ck, ck.member(*v, path, "E", true), path + ".E", 0.0, 1e7, true, "Young's modulus > 0 [MPa]").value_or(0.0);
  m.nu = number_in(ck, ck.member(*v, path, "nu", true), path + ".nu", -1.0, 0.5, true, "Poisson's ratio in (-1, 0.5)").value_or(0.0);
  m.allowable_pressure = number_in(ck, ck.member(*v, path, "allowable_pressure", true), path + ".allowable_pressure", 0.0, 1e6, true,
                                   "a contact pressure > 0 [MPa]").value_or(0.0);
  if (pin)
    m.allowable_shear = number_in(ck, ck.member(*v, path, "allowable_shear", true), path + ".allowable_shear", 0.0, 1e6, true,
                                  "a shear stress > 0 [MPa]").value_or(0.0);
  return m;
}
}  // namespace

Spec parse_spec(const std::string& text, const std::string& source_name) {
  json root = parse_json_object(text, source_name, "an object");
  JsonCheck ck;
  Spec s;
  s.source = source_name;
  ck.only(root, "", {"name", "units", "theta_deg", "types", "channels", "radius", "max_size", "clearance", "contact_shape", "contact_shapes", "loads", "materials",
                     "thickness", "optimizer", "tolerances", "friction", "flex"});
  s.name = ck.string(ck.member(root, "", "name", true), "name").value_or("");
  // The analyses' requests (their keys: synth/analysis/registry.cpp), kept as written.
  for (const char* key : {"tolerances", "friction", "flex"})
    if (const json* a = ck.member(root, "", key, false)) {
      if (a->is_object()) s.analysis_requests[key] = *a;
      else ck.fail(key, std::string("an object (docs/") + (std::string(key) == "tolerances" ? "tolerance" : "drive") + ".md)", a);
    }
  if (ck.member(root, "", "name", false) && root["name"].is_string()) {
    const std::string& n = s.name;
    // Used as the output folder's name and printed into every output: a plain file name.
    const bool plain = std::all_of(n.begin(), n.end(), [](unsigned char ch) {
      return std::isalnum(ch) || ch == '-' || ch == '_' || ch == '.' || ch == '+';
    });
    if (n.empty() || n.size() > 100 || !plain || n[0] == '.')
      ck.fail("name", "a file name of 1 to 100 letters, digits, '-', '_', '.' or '+', not starting with '.' "
                      "(it names the output folder)", &root["name"]);
  }
  if (const json* u = ck.member(root, "", "units", false)) {
    const json expected = {{"length", "mm"}, {"force", "N"}, {"stress", "MPa"}};
    if (*u != expected) ck.fail("units", "{\"length\": \"mm\", \"force\": \"N\", \"stress\": \"MPa\"} (the only units vjsynth reads)", u);
  }
  if (auto t = number_in(ck, ck.member(root, "", "theta_deg", true), "theta_deg", kMinThetaDeg, kMaxThetaDeg, false, "an angle from 1 to 89 degrees"))
    s.theta = *t * kDegToRad;
  const json* types = ck.member(root, "", "types", true);
  if (types) {
    if (!types->is_array() || types->empty()) ck.fail("types", "a non-empty list of " + type_names(), types);
    else
      for (std::size_t k = 0; k < types->size(); ++k) {
        const json& t = (*types)[k];
        const std::string p = "types[" + std::to_string(k) + "]";
        const JointFamily* f = t.is_string() ? find_family(t.get<std::string>()) : nullptr;
        if (!f || !f->synthesizable()) ck.fail(p, "one of " + type_names(), &t);
        else if (std::find(s.types.begin(), s.types.end(), t.get<std::string>()) != s.types.end()) ck.fail(p, "each type once", &t);
        else s.types.push_back(t.get<std::string>());
      }
  }
  if (const json* ch = ck.member(root, "", "channels", true)) {
    if (!ch->is_object()) ck.fail("channels", "an object {ch1, ch2}", ch);
    else {
      ck.only(*ch, "channels", {"ch1", "ch2"});
      s.ch1 = range(ck, *ch, "channels", "ch1");
      s.ch2 = range(ck, *ch, "channels", "ch2");
    }
  }
  s.radius = range(ck, root, "", "radius");
  s.max_size = number_in(ck, ck.member(root, "", "max_size", true), "max_size", kMinLength, kMaxLength, false, kLengthWords).value_or(0.0);
  // Optional: the play per side the joint is made with (the walls placed as for radius + clearance).
  // A number (both channels) or {"channel1": c1, "channel2": c2}.
  if (const json* c = ck.member(root, "", "clearance", false)) {
    if (c->is_object()) {
      ck.only(*c, "clearance", {"channel1", "channel2"});
      s.clearance = number_in(ck, ck.member(*c, "clearance", "channel1", true), "clearance.channel1", 0.0, kMaxLength, false,
                              "a play per side from 0 to 100,000 mm").value_or(0.0);
      s.clearance2 = number_in(ck, ck.member(*c, "clearance", "channel2", true), "clearance.channel2", 0.0, kMaxLength, false,
                               "a play per side from 0 to 100,000 mm");
    } else {
      s.clearance = number_in(ck, c, "clearance", 0.0, kMaxLength, false,
                              "a play per side from 0 to 100,000 mm, or {\"channel1\": ..., \"channel2\": ...}").value_or(0.0);
    }
  }
  // Optional: the contacts' shape, every contact alike (docs/model.md section 3), and contacts'
  // own shapes by name.
  if (const json* cs = ck.member(root, "", "contact_shape", false)) s.contact_shape = shape_spec(ck, *cs, "contact_shape");
  if (const json* each = ck.member(root, "", "contact_shapes", false)) {
    if (!each->is_object() || each->empty()) {
      ck.fail("contact_shapes", "an object of contacts' own shapes by name, {\"c1\": {kind, ...}, ...}", each);
    } else {
      for (auto it = each->begin(); it != each->end(); ++it) {
        const std::string p = "contact_shapes." + it.key();
        // "c<N>", and contact N in every type asked for.
        const std::string& name = it.key();
        const bool numbered = name.size() >= 2 && name.size() <= 4 && name[0] == 'c' && name[1] != '0' &&
                              std::all_of(name.begin() + 1, name.end(), [](unsigned char ch) { return std::isdigit(ch); });
        if (!numbered) {
          ck.fail(p, "a contact's name c1, c2, ... as the types' drawings name them", &it.value());
          continue;
        }
        const int n = std::stoi(name.substr(1));
        for (const std::string& t : s.types)
          if (const JointFamily* f = find_family(t); f && n > f->synthesis_contacts)
            ck.fail(p, "a contact of every type asked for (" + t + " has c1 to c" + std::to_string(f->synthesis_contacts) + ")", &it.value());
        s.contact_shapes.emplace_back(name, shape_spec(ck, it.value(), p));
      }
    }
  }
  s.thickness = number_in(ck, ck.member(root, "", "thickness", true), "thickness", kMinLength, kMaxLength, false, kLengthWords).value_or(0.0);
  if (const json* loads = ck.member(root, "", "loads", true)) {
    if (!loads->is_array() || loads->empty() || loads->size() > kMaxSpecLoadCases)
      ck.fail("loads", "a list of 1 to " + std::to_string(kMaxSpecLoadCases) + " load cases", loads);
    else
      for (std::size_t k = 0; k < loads->size(); ++k) {
        const json& l = (*loads)[k];
        const std::string p = "loads[" + std::to_string(k) + "]";
        if (!l.is_object()) { ck.fail(p, "an object {name, force, moment, point}", &l); continue; }
        ck.only(l, p, {"name", "force", "moment", "point"});
        LoadCase lc;
        lc.name = ck.name(ck.member(l, p, "name", true), p + ".name").value_or("");
        lc.force = ck.point(ck.member(l, p, "force", true), p + ".force").value_or(Vec2{});
        lc.moment = ck.number(ck.member(l, p, "moment", true), p + ".moment").value_or(0.0);
        lc.point = ck.point(ck.member(l, p, "point", true), p + ".point").value_or(Vec2{});
        s.loads.push_back(lc);
      }
  }
  if (const json* m = ck.member(root, "", "materials", true)) {
    if (!m->is_object()) ck.fail("materials", "an object {pin, link}", m);
    else {
      ck.only(*m, "materials", {"pin", "link"});
      s.pin = material(ck, *m, "materials.pin", true);
      s.link = material(ck, *m, "materials.link", false);
    }
  }
  // The optimizer block and each of its fields are optional: what is left out takes the default
  // below (OptimizerSettings), and Spec::defaults_used says so, for the outputs to state.
  const json* o = ck.member(root, "", "optimizer", false);
  if (o && !o->is_object()) ck.fail("optimizer", "an object {algorithm, max_evaluations, tolerance, seed}", o);
  const json empty = json::object();
  const json& ob = o && o->is_object() ? *o : empty;
  {
    const std::string p = "optimizer";
    ck.only(ob, p, {"algorithm", "max_evaluations", "tolerance", "seed"});
    auto defaulted = [&](const char* key, const std::string& value) {
      if (!ob.contains(key)) s.defaults_used.push_back(p + "." + key + " = " + value);
      return ob.contains(key) ? &ob[key] : nullptr;
    };
    const OptimizerSettings d;
    const std::vector<std::string>& algos = strategy_names();
    if (const json* a = defaulted("algorithm", d.algorithm)) {
      if (auto name = ck.string(a, p + ".algorithm")) {
        if (std::find(algos.begin(), algos.end(), *name) == algos.end()) ck.fail(p + ".algorithm", "one of " + join(algos), a);
        else s.optimizer.algorithm = *name;
      }
    }
    const json* me = defaulted("max_evaluations", std::to_string(d.max_evaluations));
    if (me && (!me->is_number_integer() || me->get<long long>() < 10 || me->get<long long>() > kMaxSpecEvaluations))
      ck.fail(p + ".max_evaluations", "a whole number from 10 to " + std::to_string(kMaxSpecEvaluations), me);
    else if (me) s.optimizer.max_evaluations = me->get<int>();
    if (const json* t = defaulted("tolerance", "0.0001"))
      s.optimizer.tolerance = number_in(ck, t, p + ".tolerance", 0.0, 0.1, true, "a number in (0, 0.1]").value_or(d.tolerance);
    const json* sd = defaulted("seed", std::to_string(d.seed));
    if (sd && (!sd->is_number_integer() || sd->get<long long>() < 0 || sd->get<long long>() > 4294967295LL))
      ck.fail(p + ".seed", "a whole number from 0 to 4294967295", sd);
    else if (sd) s.optimizer.seed = static_cast<unsigned>(sd->get<long long>());
  }
  ck.throw_if_any(source_name);
  return s;
}

Spec read_spec_file(const std::string& path) { return parse_spec(read_input_file(path), path); }

}  // namespace vj
