#include "synth/joints/registry.hpp"

#include "synth/joints/contact_shapes.hpp"

#include <cmath>
#include <cstdio>

#include "geometry/angles.hpp"

#include <deque>
#include <mutex>
#include <stdexcept>

#include "geometry/face_moves.hpp"
#include "synth/io/input_error.hpp"
#include "synth/joints/p1p1.hpp"
#include "synth/joints/p1p2.hpp"
#include "synth/joints/p2p2.hpp"

namespace vj {

namespace {

struct Registry {
  std::mutex lock;
  std::deque<JointFamily> families;  // a deque: registering never moves the others
};

// Clearance (issue 22): the joint made for contacts of radius r + c (walls and centers where that
// radius puts them), then the contacts given back their radius r: each stands c off every wall it
// touched, the play per side. One rule for every family, wrapped around its generator here, so
// that every caller of `make` (make_joint, synthesis, sweeps) gets it.
GeometryFile with_clearance(const std::function<GeometryFile(int, const JointParams&)>& make, int variation, const JointParams& p) {
  if (!p.has_play()) return make(variation, p);
  JointParams grown = p;
  grown.radius += p.clearance;
  for (double& r : grown.radii) r += p.clearance;
  GeometryFile g;
  try {
    g = make(variation, grown);
  } catch (const InputError& e) {
    // The generator speaks of "radius": with play it built for radius + clearance; say so.
    std::vector<std::string> said = e.problems();
    char b[160];
    std::snprintf(b, sizeof b, " (with clearance %.6g the walls are placed as for radius + clearance = %.6g: a smaller clearance or radius may fit)",
                  p.clearance, grown.radius);
    for (std::string& m : said) m += b;
    throw InputError(said);
  }
  for (Contact& c : g.joint.contacts) c.shape = Circle{circle_radius(c.shape) - p.clearance};
  if (p.clearance2 && *p.clearance2 != p.clearance) {
    // Channel 2's play: its faces (those along the second direction) moved back into their
    // material by the difference, so its contacts stand r + clearance2 off them.
    const Vec2 u2{std::cos(g.joint.theta), std::sin(g.joint.theta)};
    for (Wall& w : g.joint.walls) {
      std::vector<FaceMove> moves;
      for (std::size_t e = 0; e < w.edge_count(); ++e) {
        const Vec2 d = w.edge_end(e) - w.edge_start(e);
        if (norm(d) > 0.0 && std::fabs(cross(d * (1.0 / norm(d)), u2)) < 1e-12)
          moves.push_back({e, p.clearance - *p.clearance2, 0.0, w.edge_start(e)});
      }
      w = moved_faces(w, moves);
    }
  }
  g.joint.window = default_window(g.joint);
  if (g.generator.contains("parameters")) {
    nlohmann::json& q = g.generator["parameters"];
    if (q.contains("radius")) q["radius"] = p.radius;
    if (q.contains("radii")) {
      std::vector<double> radii;
      for (const Contact& c : g.joint.contacts) radii.push_back(circle_radius(c.shape));
      q["radii"] = radii;
    }
    q["clearance"] = p.clearance;
    if (p.clearance2) q["clearance_channel2"] = *p.clearance2;
  }
  return g;
}

// Contact shapes (issue 24): the joint made, with its play, for circles that hold the shape (the
// radius plus the polygon's farthest vertex), then each shape given its contact and the faces
// moved until it touches them (synth/joints/contact_shapes.hpp). One rule for every family.
GeometryFile with_shapes(const std::function<GeometryFile(int, const JointParams&)>& make, int variation, const JointParams& p) {
  const auto& polys = p.contact_polygons;
  if (std::all_of(polys.begin(), polys.end(), [](const std::vector<Vec2>& q) { return q.empty(); })) return with_clearance(make, variation, p);
  for (const std::vector<Vec2>& q : polys)
    if (!q.empty())
      if (const std::string why = rounded_polygon_problem(RoundedPolygon{q, p.radius}); !why.empty())
        throw InputError({"the contact's polygon is no shape: " + why});
  JointParams grown = p;
  grown.contact_polygons.clear();
  // The farthest vertex of each contact's polygon (the same for every contact with one polygon).
  const auto extent_of = [&polys](std::size_t k) {
    const std::vector<Vec2>& q = polys.size() == 1 ? polys[0] : polys[k];
    return q.empty() ? 0.0 : bounding_radius(RoundedPolygon{q, 0.0});
  };
  if (polys.size() == 1) {
    grown.radius += extent_of(0);
    for (double& r : grown.radii) r += extent_of(0);
  } else {
    if (grown.radii.empty()) grown.radii.assign(polys.size(), p.radius);
    for (std::size_t k = 0; k < grown.radii.size() && k < polys.size(); ++k) grown.radii[k] += extent_of(k);
    grown.radius = *std::max_element(grown.radii.begin(), grown.radii.end());
  }
  const GeometryFile circles = with_clearance(make, variation, grown);
  const std::size_t n = circles.joint.contacts.size();
  if (polys.size() != 1 && polys.size() != n)
    throw InputError({"contact shapes: " + std::to_string(polys.size()) + " given for " + std::to_string(n) + " contacts"});
  std::vector<double> roundings;
  std::vector<std::vector<Vec2>> each;
  for (std::size_t k = 0; k < n; ++k) {
    roundings.push_back(circle_radius(circles.joint.contacts[k].shape) - extent_of(k));
    each.push_back(polys.size() == 1 ? polys[0] : polys[k]);
  }
  return with_contact_shapes(circles, each, roundings, {p.clearance, p.clearance2.value_or(p.clearance)});
}

void add(Registry& r, JointFamily f) {
  if (f.name.empty() || !f.make || f.variations.empty())
    throw std::invalid_argument("register_family: a family needs a name, a generator and at least one variation");
  f.make = [inner = std::move(f.make)](int variation, const JointParams& p) { return with_shapes(inner, variation, p); };
  // The spec's contact shape, when its size is searched: one more design variable for every family.
  if (f.design)
    f.design = [inner = std::move(f.design), contacts = f.synthesis_contacts](const Spec& s) {
      std::vector<DesignVariable> vars = inner(s);
      for (const DesignVariable& v : shape_variables(s, contacts)) vars.push_back(v);
      return vars;
    };
  if (f.design && (!f.params || !f.constraints || !f.variation(f.synthesis_variation) || f.synthesis_contacts < 1))
    throw std::invalid_argument("register_family: " + f.name + ": a design vector needs params, constraints, "
                                "one of its variations to synthesize and its contact count");
  for (const JointFamily& g : r.families)
    if (g.name == f.name) throw std::invalid_argument("register_family: " + f.name + " is already registered");
  r.families.push_back(std::move(f));
}

Registry& registry() {
  static Registry* r = [] {
    auto* reg = new Registry;
    // The built-in families, one line each, in the order of the thesis's tables.
    add(*reg, p1p1_family());
    add(*reg, p1p2_family());
    add(*reg, p2p1_family());
    add(*reg, p2p2_family());
    return reg;
  }();
  return *r;
}

}  // namespace

std::vector<const JointFamily*> joint_families() {
  Registry& r = registry();
  std::lock_guard<std::mutex> g(r.lock);
  std::vector<const JointFamily*> out;
  for (const JointFamily& f : r.families) out.push_back(&f);
  return out;
}

std::vector<const JointFamily*> synthesizable_families() {
  std::vector<const JointFamily*> out;
  for (const JointFamily* f : joint_families())
    if (f->synthesizable()) out.push_back(f);
  return out;
}

std::string synthesizable_names() {
  std::string s;
  for (const JointFamily* f : synthesizable_families()) s += (s.empty() ? "" : ", ") + f->name;
  return s;
}

const JointFamily* find_family(const std::string& name) {
  for (const JointFamily* f : joint_families())
    if (f->name == name) return f;
  return nullptr;
}

const JointFamily& joint_family(const std::string& name, const std::string& field) {
  if (const JointFamily* f = find_family(name)) return *f;
  std::string names;
  for (const JointFamily* f : joint_families()) names += (names.empty() ? "" : ", ") + f->name;
  throw InputError({field + ": expected one of " + names + ", got \"" + name + "\""});
}

const JointFamily& register_family(JointFamily family) {
  Registry& r = registry();
  std::lock_guard<std::mutex> g(r.lock);
  add(r, std::move(family));
  return r.families.back();
}

std::vector<JointVariant> joint_variants() {
  std::vector<JointVariant> out;
  for (const JointFamily* f : joint_families())
    for (const Variation& v : f->variations)
      out.push_back({f->name, v.number, v.thesis_valid, v.thesis_reason, f->pair1_needs, f->pair2_needs});
  return out;
}

std::vector<std::string> joint_request_problems(const std::string& type, int variation, const JointParams& p,
                                                FieldStyle style) {
  std::vector<std::string> problems;
  const JointFamily* f = find_family(type);
  if (!f) {
    std::string names;
    for (const JointFamily* k : joint_families()) names += (names.empty() ? "" : ", ") + k->name;
    problems.push_back((style == FieldStyle::cli ? "TYPE" : "type") + std::string(": expected one of ") + names + ", got \"" +
                       type + "\"");
  } else if (!f->variation(variation)) {
    std::string numbers;
    for (const Variation& v : f->variations) numbers += (numbers.empty() ? "" : ", ") + std::to_string(v.number);
    problems.push_back(field_name("variation", style) + ": " + type + " has variation" + (f->variations.size() > 1 ? "s " : " ") +
                       numbers + ", got " + std::to_string(variation));
  }
  auto number = [](double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%g", v);
    return std::string(b);
  };
  for (auto [name, v] : {std::pair{"ch1", p.ch1}, std::pair{"ch2", p.ch2}})
    if (!(v > 0.0 && v <= kMaxGeneratorLength))
      problems.push_back(field_name(name, style) + ": expected a number > 0 and at most 1e6, got " + number(v));
  const double theta_deg = p.theta / kDegToRad;
  if (!(theta_deg > 0.0 && theta_deg < 90.0))
    problems.push_back((style == FieldStyle::cli ? "--theta" : "theta_deg") + std::string(": expected an angle in (0, 90) degrees, got ") +
                       number(theta_deg));
  if (!(p.radius >= 0.0 && p.radius <= kMaxGeneratorLength))
    problems.push_back(field_name("radius", style) + ": expected a number >= 0 and at most 1e6, got " + number(p.radius));
  for (std::size_t i = 0; i < p.radii.size(); ++i)
    if (!(p.radii[i] >= 0.0 && p.radii[i] <= kMaxGeneratorLength))
      problems.push_back(field_name("radii", style) + "[" + std::to_string(i) + "]: expected a number >= 0 and at most 1e6, got " +
                         number(p.radii[i]));
  if (!(p.clearance >= 0.0 && p.clearance <= kMaxGeneratorLength))
    problems.push_back(field_name("clearance", style) + ": expected a play per side >= 0 and at most 1e6, got " + number(p.clearance));
  if (p.clearance2 && !(*p.clearance2 >= 0.0 && *p.clearance2 <= kMaxGeneratorLength))
    problems.push_back(field_name("clearance2", style) + ": expected channel 2's play per side >= 0 and at most 1e6, got " + number(*p.clearance2));
  for (auto [name, v] : {std::pair{"offset", p.offset}, std::pair{"start_offset", p.start_offset}})
    if (!(std::fabs(v) <= kMaxGeneratorLength))
      problems.push_back(field_name(name, style) + ": expected a number within +-1e6 (negative: the default), got " + number(v));
  return problems;
}

GeometryFile make_checked_joint(const std::string& type, int variation, const JointParams& p, FieldStyle style) {
  if (auto problems = joint_request_problems(type, variation, p, style); !problems.empty()) throw InputError(problems);
  GeometryFile g = make_joint(type, variation, p);
  check_generated(g);
  return g;
}

void check_generated(const GeometryFile& g) {
  // What the generator made must read back: the geometry file's own checks, on its own text, so
  // no edge writes a file that `eval` then refuses.
  try {
    parse_geometry(geometry_to_json(g).dump(), "the generated joint");
  } catch (const InputError& e) {
    std::vector<std::string> p = e.problems();
    for (std::string& s : p) s += " (the parameters make a joint beyond the geometry file's limits)";
    throw InputError(p);
  }
}

GeometryFile make_joint(const std::string& type, int variation, const JointParams& p) {
  const JointFamily& f = joint_family(type);
  if (!f.variation(variation)) {
    std::string numbers;
    for (const Variation& v : f.variations) numbers += (numbers.empty() ? "" : ", ") + std::to_string(v.number);
    throw InputError({"--variation: " + type + " has variation" + (f.variations.size() > 1 ? "s " : " ") + numbers + ", got " +
                      std::to_string(variation)});
  }
  return f.make(variation, p);
}

}  // namespace vj
