#include "cad/dxf_write.hpp"

#include "synth/io/atomic_file.hpp"

#include "cad/joint_dimensions.hpp"
#include "cad/link_outline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <map>
#include <iterator>
#include <fstream>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include <unistd.h>

#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>

namespace vj {

namespace {
const char* kWallLayer = "STATIONARY_LINK";
const char* kPinLayer = "MOVING_LINK_PINS";
const char* kLinkLayer = "MOVING_LINK";
const char* kPosesLayer = "MOVING_LINK_POSES";
const char* kDimLayer = "DIMENSIONS";

// Colours (AutoCAD Color Index): 7 is white on a dark background and black on a light one, so the
// plates show on either (250, what they had, is nearly invisible on a dark one).
constexpr int kColourForeground = 7, kColourRed = 1, kColourCyan = 4, kColourGreen = 3, kColourGrey = 8;

// dxflib writes a DIMENSION without its block name (group 2) and with a measurement (group 42) of
// 0: each DIMENSION, in the order written, gets the name of the block that draws it, right after
// its AcDbDimension marker, and its measured value.
std::string with_dimension_blocks(const std::string& text, const std::vector<std::pair<std::string, double>>& dims) {
  std::istringstream in(text);
  std::string c, v, out;
  std::size_t next = 0;
  bool in_dimension = false;
  char value[64];
  while (std::getline(in, c) && std::getline(in, v)) {
    const int code = std::atoi(c.c_str());
    if (code == 0) in_dimension = v == "DIMENSION" && next < dims.size() && ++next;
    if (in_dimension && code == 42) {
      std::snprintf(value, sizeof value, "%.17g", dims[next - 1].second);
      v = value;
    }
    out += c + "\n" + v + "\n";
    if (in_dimension && code == 100 && v == "AcDbDimension") out += "  2\n" + dims[next - 1].first + "\n";
  }
  return out;
}

// dxflib's OBJECTS section leaves its dictionaries' entries without their owner (group 330), which
// a DXF reader's audit then repairs (13 repairs in ezdxf, issue 13). Each object listed by a
// dictionary (group 350) gets that dictionary as its owner: an owner group already there (outside
// the 102 reactor groups, before the first subclass marker 100) is corrected, else one is added.
std::string with_owner_handles(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> pairs;  // (code line, value line) as written
  {
    std::istringstream in(text);
    std::string c, v;
    while (std::getline(in, c) && std::getline(in, v)) pairs.emplace_back(c, v);
  }
  auto code = [](const std::string& c) { return std::atoi(c.c_str()); };
  std::size_t begin = 0, end = 0;
  for (std::size_t k = 0; k + 1 < pairs.size(); ++k)
    if (code(pairs[k].first) == 2 && pairs[k].second == "OBJECTS") begin = k + 1;
    else if (begin && !end && code(pairs[k].first) == 0 && pairs[k].second == "ENDSEC") end = k;
  if (!begin || !end) return text;
  std::map<std::string, std::string> owner;
  std::string handle;
  for (std::size_t k = begin; k < end; ++k) {
    const int c = code(pairs[k].first);
    if (c == 0) handle.clear();
    else if (c == 5) handle = pairs[k].second;
    else if (c == 350 && !handle.empty()) owner.emplace(pairs[k].second, handle);
  }
  std::vector<std::pair<std::string, std::string>> out(pairs.begin(), pairs.begin() + static_cast<long>(begin));
  for (std::size_t k = begin; k < end;) {
    std::size_t next = k + 1;  // this object: [k, next)
    while (next < end && code(pairs[next].first) != 0) ++next;
    std::vector<std::pair<std::string, std::string>> obj(pairs.begin() + static_cast<long>(k), pairs.begin() + static_cast<long>(next));
    std::string h;
    std::size_t at_handle = 0, after_reactors = 0, first_subclass = obj.size();
    bool in_group = false;
    long own = -1;
    for (std::size_t i = 1; i < obj.size(); ++i) {
      const int c = code(obj[i].first);
      if (c == 5 && h.empty()) { h = obj[i].second; at_handle = i; after_reactors = i; }
      else if (c == 102) { in_group = obj[i].second.rfind("{", 0) == 0; if (!in_group) after_reactors = i; }
      else if (c == 100 && first_subclass == obj.size()) first_subclass = i;
      else if (c == 330 && !in_group && i < first_subclass && own < 0) own = static_cast<long>(i);
    }
    const auto o = owner.find(h);
    if (!h.empty() && o != owner.end()) {
      if (own >= 0) obj[static_cast<std::size_t>(own)].second = o->second;
      else obj.insert(obj.begin() + static_cast<long>(std::max(at_handle, after_reactors) + 1), {"330", o->second});
    }
    out.insert(out.end(), obj.begin(), obj.end());
    k = next;
  }
  out.insert(out.end(), pairs.begin() + static_cast<long>(end), pairs.end());
  std::string s;
  for (const auto& [c, v] : out) s += c + "\n" + v + "\n";
  return s;
}

class Reader : public DL_CreationAdapter {
 public:
  DxfContent content;
  void addLayer(const DL_LayerData& d) override { content.layers.push_back(d.name); }
  void addLine(const DL_LineData& d) override {
    content.lines.push_back({getAttributes().getLayer(), {d.x1, d.y1}, {d.x2, d.y2}});
  }
  void addCircle(const DL_CircleData& d) override {
    content.circles.push_back({getAttributes().getLayer(), {d.cx, d.cy}, d.radius});
  }
  void addPolyline(const DL_PolylineData& d) override {
    content.polylines.push_back({getAttributes().getLayer(), {}, (d.flags & 1) != 0});
  }
  void addVertex(const DL_VertexData& d) override {
    if (!content.polylines.empty()) content.polylines.back().points.push_back({d.x, d.y});
  }
};
}  // namespace

std::string dxf_text(const Joint& j, const std::string& length_unit, const std::vector<Pose>& poses) {
  // $INSUNITS codes (AutoCAD's DXF reference): 1 inches, 4 millimetres, 5 centimetres, 6 metres.
  const int insunits = length_unit == "mm" ? 4 : length_unit == "cm" ? 5 : length_unit == "m" ? 6 : length_unit == "in" ? 1 : 0;
  // dxflib writes only to a file name: a private directory of this process's own (mkdtemp, mode
  // 0700) holds that file while it is written and read back, and both are removed after.
  namespace fs = std::filesystem;
  std::string scratch = (fs::temp_directory_path() / "vjsynth-dxf-XXXXXX").string();
  if (!::mkdtemp(scratch.data())) throw std::runtime_error("cannot make a private directory under " + fs::temp_directory_path().string());
  const std::string tmp = scratch + "/joint.dxf";
  register_temporary(tmp);
  struct Cleanup {
    std::string dir, file;
    ~Cleanup() {
      ::unlink(file.c_str());
      ::rmdir(dir.c_str());
      unregister_temporary(file);
    }
  } cleanup{scratch, tmp};
  // What is drawn, and the size of its text: a fiftieth of the region drawn.
  const Box box = cad_box(j);
  const double extent = std::max(box.x.hi - box.x.lo, box.y.hi - box.y.lo);
  const double text_height = 0.02 * extent;
  const std::vector<JointDimension> dims = joint_dimensions(j, extent);
  std::vector<std::pair<std::string, double>> dim_blocks;
  for (std::size_t k = 0; k < dims.size(); ++k) dim_blocks.emplace_back("*D" + std::to_string(k + 1), dims[k].value);
  DL_Dxf dxf;
  std::unique_ptr<DL_WriterA> dw(dxf.out(tmp.c_str(), DL_Codes::AC1015));
  if (!dw) throw std::runtime_error("cannot write " + tmp);
  dxf.writeHeader(*dw);
  dw->dxfString(9, "$INSUNITS");
  dw->dxfInt(70, insunits);
  dw->sectionEnd();
  dw->sectionTables();
  dxf.writeVPort(*dw);
  dw->tableLinetypes(3);
  dxf.writeLinetype(*dw, DL_LinetypeData("BYBLOCK", "BYBLOCK", 0, 0, 0.0));
  dxf.writeLinetype(*dw, DL_LinetypeData("BYLAYER", "BYLAYER", 0, 0, 0.0));
  dxf.writeLinetype(*dw, DL_LinetypeData("CONTINUOUS", "Continuous", 0, 0, 0.0));
  dw->tableEnd();
  dw->tableLayers(poses.empty() ? 5 : 6);
  auto layer = [&](const char* name, int colour) {
    dxf.writeLayer(*dw, DL_LayerData(name, 0), DL_Attributes("", colour, 100, "CONTINUOUS", 1.0));
  };
  layer("0", kColourForeground);
  layer(kWallLayer, kColourForeground);
  layer(kPinLayer, kColourRed);
  layer(kLinkLayer, kColourCyan);
  layer(kDimLayer, kColourGreen);
  if (!poses.empty()) layer(kPosesLayer, kColourGrey);
  dw->tableEnd();
  dw->tableStyle(1);
  dxf.writeStyle(*dw, DL_StyleData("Standard", 0, 2.5, 1.0, 0.0, 0, 2.5, "txt", ""));
  dw->tableEnd();
  dxf.writeView(*dw);
  dxf.writeUcs(*dw);
  dw->tableAppid(1);
  dxf.writeAppid(*dw, "ACAD");
  dw->tableEnd();
  // The dimension style a CAD program regenerates the dimensions with: arrow size, extension line
  // extension and offset, text gap, text height, all in the drawing's unit.
  dxf.writeDimStyle(*dw, 0.6 * text_height, 0.5 * text_height, 0.25 * text_height, 0.25 * text_height, text_height);
  // The dimensions, each drawn by a block of its own (*D1, *D2, ...) that a CAD program shows
  // and regenerates when the dimension is edited.
  dxf.writeBlockRecord(*dw);
  for (const auto& [name, value] : dim_blocks) dxf.writeBlockRecord(*dw, name);
  dw->tableEnd();
  dw->sectionEnd();
  dw->sectionBlocks();
  dxf.writeBlock(*dw, DL_BlockData("*Model_Space", 0, 0.0, 0.0, 0.0));
  dxf.writeEndBlock(*dw, "*Model_Space");
  dxf.writeBlock(*dw, DL_BlockData("*Paper_Space", 0, 0.0, 0.0, 0.0));
  dxf.writeEndBlock(*dw, "*Paper_Space");
  dxf.writeBlock(*dw, DL_BlockData("*Paper_Space0", 0, 0.0, 0.0, 0.0));
  dxf.writeEndBlock(*dw, "*Paper_Space0");
  const DL_Attributes by_block("0", 0, -1, "BYBLOCK", 1.0);  // colour and line type of the DIMENSION
  // Where each dimension's text goes: past the measured line's end b, along it.
  auto text_point = [&](const JointDimension& d) {
    const Vec2 u = (1.0 / norm(d.b - d.a)) * (d.b - d.a);
    return d.b + (1.5 * text_height) * u;
  };
  auto label = [&](const JointDimension& d) {
    char t[64];
    std::snprintf(t, sizeof t, d.kind == JointDimension::Kind::pin_diameter ? "%%%%c%.4g" : "%.4g", d.value);
    return std::string(t);
  };
  for (std::size_t k = 0; k < dims.size(); ++k) {
    const JointDimension& d = dims[k];
    dxf.writeBlock(*dw, DL_BlockData(dim_blocks[k].first, 1, 0.0, 0.0, 0.0));
    // The dimension line between the two measured points, an arrow at each end (closed, filled),
    // the line carried on to the text.
    const Vec2 u = (1.0 / norm(d.b - d.a)) * (d.b - d.a), n = perp(u);
    const double arrow = std::min(0.6 * text_height, 0.3 * d.value);
    const Vec2 t = text_point(d);
    dxf.writeLine(*dw, DL_LineData(d.a.x, d.a.y, 0.0, t.x, t.y, 0.0), by_block);
    for (const auto& [tip, dir] : {std::pair<Vec2, Vec2>{d.a, u}, std::pair<Vec2, Vec2>{d.b, -1.0 * u}}) {
      const Vec2 p = tip + arrow * dir + (arrow / 6.0) * n, q = tip + arrow * dir - (arrow / 6.0) * n;
      dxf.writeSolid(*dw, DL_SolidData(tip.x, tip.y, 0.0, p.x, p.y, 0.0, q.x, q.y, 0.0, q.x, q.y, 0.0, 0.0), by_block);
    }
    const double angle = std::atan2(u.y, u.x);  // [rad]: dxflib writes degrees
    const bool flip = angle > 0.5 * M_PI || angle < -0.5 * M_PI;  // keep the text upright
    dxf.writeText(*dw, DL_TextData(t.x, t.y, 0.0, t.x, t.y, 0.0, text_height, 1.0, 0, flip ? 2 : 0, 2, label(d), "Standard",
                                   flip ? angle + M_PI : angle),
                  by_block);
    dxf.writeEndBlock(*dw, dim_blocks[k].first);
  }
  dw->sectionEnd();
  dw->sectionEntities();
  const DL_Attributes walls(kWallLayer, 256, -1, "BYLAYER", 1.0), pins(kPinLayer, 256, -1, "BYLAYER", 1.0),
      link(kLinkLayer, 256, -1, "BYLAYER", 1.0);
  auto polyline = [&](const std::vector<Vec2>& pts, bool closed, const DL_Attributes& at) {
    dxf.writePolyline(*dw, DL_PolylineData(static_cast<int>(pts.size()), 0, 0, closed ? 1 : 0), at);
    for (const Vec2& v : pts) dxf.writeVertex(*dw, DL_VertexData(v.x, v.y, 0.0, 0.0));
    dxf.writePolylineEnd(*dw);
  };
  for (const Wall& w : j.walls) {
    if (w.has_arcs()) {
      // A wall with arcs, whole and unclipped (clipping reads straight edges): its arcs as bulges,
      // so that a CAD program sees the arcs read.
      const std::size_t n = w.points.size();
      dxf.writePolyline(*dw, DL_PolylineData(static_cast<int>(n), 0, 0, w.closed ? 1 : 0), walls);
      for (std::size_t k = 0; k < n; ++k) dxf.writeVertex(*dw, DL_VertexData(w.points[k].x, w.points[k].y, 0.0, w.edge_bulge(k)));
      dxf.writePolylineEnd(*dw);
      continue;
    }
    if (w.closed) {
      const std::vector<Vec2> p = clip_polygon(w.points, box);
      if (!p.empty()) polyline(p, true, walls);
    } else {
      for (const auto& piece : clip_polyline(w.points, box)) polyline(piece, false, walls);
    }
  }
  // The pins and the link's body (cad/link_outline.hpp) at pose q (world frame). The body holds
  // every pin with a margin of its largest radius (a tenth of the joint's size for point contacts).
  const double grow = largest_radius(j) > 0.0 ? 2.0 * largest_radius(j) : 0.1 * joint_scale(j);
  auto moving_link = [&](const Pose& q, const DL_Attributes& pin_at, const DL_Attributes& link_at) {
    std::vector<Vec2> centers;
    for (const Contact& c : j.contacts) {
      const Vec2 p = contact_world(c, q);
      if (const RoundedPolygon* rp = std::get_if<RoundedPolygon>(&c.shape); rp && rp->polygon.size() > 1) {
        // A shape that is not a circle: its closed outline, arcs as bulges (exact at convex corners).
        std::vector<Vec2> world;
        for (const Vec2& v : rp->polygon) world.push_back(p + rotate(v, q.psi));
        const std::vector<BulgeVertex> outline = rounded_polygon_outline(world, rp->radius);
        dxf.writePolyline(*dw, DL_PolylineData(static_cast<int>(outline.size()), 0, 0, 1), pin_at);
        for (const BulgeVertex& v : outline) dxf.writeVertex(*dw, DL_VertexData(v.p.x, v.p.y, 0.0, v.bulge));
        dxf.writePolylineEnd(*dw);
        centers.push_back(p);
        continue;
      }
      const std::optional<InnerDisk> disk = as_circle(c.shape);
      const Vec2 at = p + rotate(disk->offset, q.psi);
      const double r = disk->radius;
      if (r > 0.0) dxf.writeCircle(*dw, DL_CircleData(at.x, at.y, 0.0, r), pin_at);
      else dxf.writePoint(*dw, DL_PointData(at.x, at.y, 0.0), pin_at);  // a point contact
      centers.push_back(p);
    }
    const std::vector<BulgeVertex> body = rounded_hull(centers, grow);
    if (body.empty()) return;
    dxf.writePolyline(*dw, DL_PolylineData(static_cast<int>(body.size()), 0, 0, 1), link_at);
    for (const BulgeVertex& v : body) dxf.writeVertex(*dw, DL_VertexData(v.p.x, v.p.y, 0.0, v.bulge));
    dxf.writePolylineEnd(*dw);
  };
  moving_link(Pose{}, pins, link);
  const DL_Attributes along(kPosesLayer, 256, -1, "BYLAYER", 1.0);
  for (const Pose& q : poses) moving_link(q, along, along);
  // Dimensions: linear (type 0) across a channel, rotated to the measured direction (group 50),
  // diametric (type 3) on a pin; 32: the block is this dimension's own. dimScale 1: the block is
  // drawn at the sizes above.
  const DL_Attributes dim_at(kDimLayer, 256, -1, "BYLAYER", 1.0);
  for (const JointDimension& d : dims) {
    const Vec2 t = text_point(d);
    const bool diameter = d.kind == JointDimension::Kind::pin_diameter;
    DL_DimensionData data(d.b.x, d.b.y, 0.0, t.x, t.y, 0.0, (diameter ? 3 : 0) | 32, 5, 1, 1.0, "", "Standard", 0.0, 1.0, 1.0);
    data.arrow1Flipped = data.arrow2Flipped = false;  // dxflib's constructor leaves them unset (groups 74, 75)
    if (diameter) {
      dxf.writeDimDiametric(*dw, data, DL_DimDiametricData(d.a.x, d.a.y, 0.0, 0.0), dim_at);
    } else {
      const double angle = std::atan2(d.b.y - d.a.y, d.b.x - d.a.x);  // [rad]: dxflib writes degrees
      dxf.writeDimLinear(*dw, data, DL_DimLinearData(d.a.x, d.a.y, 0.0, d.b.x, d.b.y, 0.0, angle, 0.0), dim_at);
    }
  }
  dw->sectionEnd();
  dxf.writeObjects(*dw);
  dxf.writeObjectsEnd(*dw);
  dw->dxfEOF();
  dw->close();
  std::ifstream in(tmp, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  if (!in.eof() && in.fail()) throw std::runtime_error("cannot read back " + tmp);
  return with_owner_handles(with_dimension_blocks(text, dim_blocks));
}

void export_dxf(const Joint& j, const std::string& path, const std::string& length_unit, const std::vector<Pose>& poses,
                WritePolicy policy) {
  write_file_atomic(path, dxf_text(j, length_unit, poses), policy);
}

Box cad_box(const Joint& j) {
  const Interval win = j.window ? *j.window : default_window(j);
  double x0 = kInf, x1 = -kInf, y0 = kInf, y1 = -kInf;
  for (double x : {win.lo, 0.0, win.hi}) {
    if (!win.contains(x)) continue;
    for (const Contact& c : j.contacts) {
      const Vec2 p = contact_world(c, Pose{x, desired_y(j, x), 0.0});
      const double r = bounding_radius(c.shape);
      x0 = std::min(x0, p.x - r); x1 = std::max(x1, p.x + r);
      y0 = std::min(y0, p.y - r); y1 = std::max(y1, p.y + r);
    }
  }
  const double margin = std::max(0.25 * std::max(x1 - x0, y1 - y0), 2.0 * largest_radius(j));
  return {{x0 - margin, x1 + margin}, {y0 - margin, y1 + margin}};
}

DxfContent read_dxf(const std::string& path) {
  Reader r;
  DL_Dxf dxf;
  if (!dxf.in(path, &r)) throw std::runtime_error("cannot read DXF " + path);
  return r.content;
}

}  // namespace vj
