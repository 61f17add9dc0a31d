// vjsynth.Geometry: a joint's stationary link (walls, world frame) and moving link (contacts,
// moving frame at q = 0), as in a geometry file (README.md, "The geometry file"). Immutable.
#include <optional>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "cad/drawn_walls.hpp"
#include "bindings.hpp"
#include "json_py.hpp"
#include "geometry/angles.hpp"
#include "geometry/contact_shape.hpp"
#include "synth/io/atomic_file.hpp"
#include "synth/io/input_error.hpp"
#include "synth/joints/contact_shapes.hpp"
#include "synth/joints/registry.hpp"

namespace py = pybind11;

namespace vj::pymod {

namespace {

PyGeometry wrap(GeometryFile g) { return PyGeometry{std::make_shared<const GeometryFile>(std::move(g))}; }

PyGeometry from_family(const std::string& type, int variation, double theta_deg, double ch1, double ch2, double radius,
                       const std::optional<std::vector<double>>& radii, const std::optional<double>& offset,
                       const std::optional<double>& start_offset, double clearance, const std::optional<double>& clearance2,
                       const std::vector<std::string>& shapes) {
  JointParams p;
  p.clearance = clearance;
  p.clearance2 = clearance2;
  p.theta = theta_deg * kDegToRad;
  p.ch1 = ch1;
  p.ch2 = ch2;
  p.radius = radius;
  if (radii) p.radii = *radii;
  std::vector<std::string> given;
  for (auto [name, v] : {std::pair{"offset", offset}, std::pair{"start_offset", start_offset}})
    if (v && !(*v >= 0.0)) given.push_back(std::string(name) + ": expected a number >= 0 or None (the default), got " + std::to_string(*v));
  if (!given.empty()) throw InputError(given);
  p.offset = offset.value_or(-1.0);  // JointParams' own "the default"
  p.start_offset = start_offset.value_or(-1.0);
  return wrap(make_shaped_joint(type, variation, p, shapes, FieldStyle::python));
}

py::object contacts_of(const PyGeometry& g) {
  py::list out;
  for (const Contact& c : g.file->joint.contacts) {
    py::dict d;
    d["name"] = c.name;
    d["center"] = py::make_tuple(c.center.x, c.center.y);
    d["radius"] = piece_radius(c.shape);  // a circle's radius, or a rounded polygon's rounding
    d["shape"] = shape_kind(c.shape);
    if (const RoundedPolygon* rp = std::get_if<RoundedPolygon>(&c.shape)) {
      py::list poly;
      for (const Vec2& v : rp->polygon) poly.append(py::make_tuple(v.x, v.y));
      d["polygon"] = poly;  // vertices about the center, moving frame at pose 0
    }
    out.append(d);
  }
  return std::move(out);
}

py::object walls_of(const PyGeometry& g) {
  py::list out;
  for (const Wall& w : g.file->joint.walls) {
    py::array_t<double> pts({static_cast<py::ssize_t>(w.points.size()), py::ssize_t{2}});
    auto a = pts.mutable_unchecked<2>();
    for (std::size_t i = 0; i < w.points.size(); ++i) {
      a(i, 0) = w.points[i].x;
      a(i, 1) = w.points[i].y;
    }
    py::dict d;
    d["points"] = read_only(pts);
    d["closed"] = w.closed;
    py::list bulges;  // one per edge, 0 for a straight one (geometry/shapes.hpp: WallPiece)
    for (std::size_t e = 0; e < w.edge_count(); ++e) bulges.append(w.edge_bulge(e));
    d["bulges"] = bulges;
    out.append(d);
  }
  return std::move(out);
}

}  // namespace

void bind_geometry(py::module_& m) {
  py::class_<PyGeometry>(m, "Geometry",
                         "A joint: walls of the stationary link (world frame) and contacts of the moving link (moving "
                         "frame at q = 0), as in a geometry file (README.md, 'The geometry file'). Lengths in `length_unit`; "
                         "immutable. Make one with from_file, from_dict, from_json or from_family.")
      .def_static("from_file", [](const std::string& path) { return wrap(read_geometry_file(path)); }, py::arg("path"),
                  "Read and validate a geometry file; InputError names the file and every bad field.")
      .def_static("from_json", [](const std::string& text, const std::string& source) { return wrap(parse_geometry(text, source)); },
                  py::arg("text"), py::arg("source") = "geometry JSON",
                  "Parse geometry-file JSON; `source` names it in errors.")
      .def_static("from_dict",
                  [](const py::dict& d, const std::string& source) {
                    return wrap(parse_geometry(from_python(d, source).dump(), source));
                  },
                  py::arg("data"), py::arg("source") = "geometry dict",
                  "Validate a dict of the geometry file's form (to_dict() gives one); errors name `source` and the field path.")
      .def_static("from_family", &from_family, py::arg("type"), py::arg("variation") = 1, py::kw_only(),
                  py::arg("theta_deg") = 76.0, py::arg("ch1") = 1.0, py::arg("ch2") = 1.0, py::arg("radius") = 0.1,
                  py::arg("radii") = py::none(), py::arg("offset") = py::none(), py::arg("start_offset") = py::none(),
                  py::arg("clearance") = 0.0, py::arg("clearance2") = py::none(), py::arg("shapes") = std::vector<std::string>{},
                  "A joint family's generator (`vjsynth geometry TYPE`): type one of vjsynth.joint_types(), the "
                  "variation, the translation angle [deg], channel widths between contact-center lines, the contact "
                  "radius (0: point contacts), P2P2's four radii c1..c4, for P1P1 v3 / P1P2 the wall offsets "
                  "(None: the generator's default), and the clearance, the play per side between each contact and its "
                  "walls (walls placed as for radius + clearance), and channel 2's where it differs (clearance2); shapes: contacts that are not "
                  "circles, as `vjsynth geometry --shape` takes them ('capsule:length=0.05' for every contact, 'c3=square:size=0.04' "
                  "for one; rounded by radius; docs/joints.md). Defaults are Appendix A.2's joint (76 deg, 1, 1, 0.1).")
      .def_property_readonly("theta_deg", [](const PyGeometry& g) { return g.file->joint.theta * kRadToDeg; },
                             "Translation angle of the second direction [deg].")
      .def_property_readonly("theta_rad", [](const PyGeometry& g) { return g.file->joint.theta; }, "Translation angle of the second direction [rad]; theta_deg in degrees.")
      .def_property_readonly("length_unit",
                             [](const PyGeometry& g) -> py::object {
                               return none_if_empty(g.file->length_unit);
                             },
                             "The file's length unit ('mm', 'cm', 'm', 'in'), or None: the thesis's joint units.")
      .def_property_readonly("contacts", &contacts_of,
                             "The moving link's contacts: dicts of name, center (x, y) [moving frame], radius (a circle's, or a rounded polygon's rounding), shape ('circle' or 'rounded_polygon'), and for a rounded polygon its polygon (vertices about the center, moving frame at pose 0).")
      .def_property_readonly("walls", &walls_of,
                             "The stationary link's walls: dicts of points (read-only (n, 2) array, world frame), closed, and bulges "
                             "(one per edge: tan(sweep / 4) of its arc, counter-clockwise positive; 0 a straight edge).")
      .def_property_readonly("window",
                             [](const PyGeometry& g) -> py::object {
                               if (!g.file->joint.window) return py::none();
                               return py::make_tuple(g.file->joint.window->lo, g.file->joint.window->hi);
                             },
                             "The file's x-range to analyse (lo, hi) [length], or None (evaluate then takes the default).")
      .def_property_readonly("generator",
                             [](const PyGeometry& g) { return to_python(g.file->generator); },
                             "How the joint was made ({type, variation, parameters, source}), or None.")
      .def(
          "with_walls_from_dxf",
          [](const PyGeometry& g, const std::string& path, const std::string& layer, std::optional<double> chord_tol,
             std::optional<double> join_tol, bool strict) {
            DrawnWallsOptions o;
            o.layer = layer;
            o.chord_tol = chord_tol;
            o.join_tol = join_tol;
            o.strict = strict;
            DrawnWalls d = walls_from_dxf(*g.file, path, o);
            nlohmann::json report = drawn_walls_json(d);  // eval --json's walls_dxf, and:
            report["warnings"] = d.warnings;
            report["factor"] = d.factor;
            return py::make_tuple(wrap(std::move(d.geometry)), to_python(report));
          },
          py::arg("path"), py::kw_only(), py::arg("layer") = "STATIONARY_LINK", py::arg("chord_tol") = py::none(),
          py::arg("join_tol") = py::none(), py::arg("strict") = false,
          "This joint with its stationary link read from a CAD drawing (`vjsynth eval --walls-dxf`, docs/cad.md): "
          "(geometry, report). The drawing's walls are converted to this geometry's length unit when both state one; "
          "chord_tol (a curve's largest distance from its chords) and join_tol (ends joined) are lengths in this "
          "geometry's unit, by default 1e-4 and 1e-5 of the joint's size. The report: warnings (what was not read "
          "exactly; strict=True makes them an InputError), notes, factor (drawing length times it = this unit), "
          "deviation (the walls read lie within it of the walls drawn), largest_gap_joined, chord_tol, join_tol, "
          "entities.")
      .def("to_dict", [](const PyGeometry& g) { return to_python(geometry_to_json(*g.file)); },
           "The geometry file's JSON as a dict (reads back with from_dict).")
      .def("to_json", [](const PyGeometry& g) { return geometry_to_json(*g.file).dump(2) + "\n"; },
           "The geometry file's text, as `vjsynth geometry` and `synth` write it.")
      .def("save",
           [](const PyGeometry& g, const std::string& path, bool force) {
             const WritePolicy policy{force};
             check_output_file(path, "path", policy);
             write_file_atomic(path, geometry_to_json(*g.file).dump(2) + "\n", policy);
           },
           py::arg("path"), py::kw_only(), py::arg("force") = false,
           "Write the geometry file atomically (a reader never sees half a file). Only a regular file or a new name is "
           "written; force=True writes through a symbolic link, a device or a FIFO (never replacing it).")
      .def("__reduce__",  // pickled as the factory and its text, never through __new__ (module.cpp)
           [](const py::object& self) {
             const PyGeometry& g = self.cast<const PyGeometry&>();
             return py::make_tuple(py::module_::import("vjsynth").attr("_geometry_from_json"),
                                   py::make_tuple(geometry_to_json(*g.file).dump(), "pickled geometry"));
           })
      .def("__repr__", [](const PyGeometry& g) {
        const auto& j = g.file->joint;
        std::string type = g.file->generator.is_object() && g.file->generator.contains("type") && g.file->generator["type"].is_string()
                               ? g.file->generator["type"].get<std::string>() + ", "
                               : "";
        char b[200];
        std::snprintf(b, sizeof b, "<vjsynth.Geometry %stheta %.6g deg, %zu contacts, %zu walls>", type.c_str(), j.theta * kRadToDeg,
                      j.contacts.size(), j.walls.size());
        return std::string(b);
      });
  m.def("joint_types", [] {
    std::vector<std::string> names;
    for (const JointFamily* f : joint_families()) names.push_back(f->name);
    return names;
  }, "The joint families vjsynth knows, in table order (Geometry.from_family's types).");
  m.def("synthesizable_types", [] {
    std::vector<std::string> names;
    for (const JointFamily* f : synthesizable_families()) names.push_back(f->name);
    return names;
  }, "The families synthesize, compare and sweep build.");
}

}  // namespace vj::pymod
