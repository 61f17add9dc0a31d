#include "cad/dxf_write.hpp"

#include "synth/io/atomic_file.hpp"

#include <algorithm>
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
  dw->tableLayers(poses.empty() ? 4 : 5);
  dxf.writeLayer(*dw, DL_LayerData("0", 0), DL_Attributes("", DL_Codes::black, 100, "CONTINUOUS", 1.0));
  dxf.writeLayer(*dw, DL_LayerData(kWallLayer, 0), DL_Attributes("", DL_Codes::black, 100, "CONTINUOUS", 1.0));
  dxf.writeLayer(*dw, DL_LayerData(kPinLayer, 0), DL_Attributes("", DL_Codes::red, 100, "CONTINUOUS", 1.0));
  dxf.writeLayer(*dw, DL_LayerData(kLinkLayer, 0), DL_Attributes("", DL_Codes::blue, 100, "CONTINUOUS", 1.0));
  if (!poses.empty()) dxf.writeLayer(*dw, DL_LayerData(kPosesLayer, 0), DL_Attributes("", DL_Codes::l_gray, 100, "CONTINUOUS", 1.0));
  dw->tableEnd();
  dw->tableStyle(1);
  dxf.writeStyle(*dw, DL_StyleData("Standard", 0, 2.5, 1.0, 0.0, 0, 2.5, "txt", ""));
  dw->tableEnd();
  dxf.writeView(*dw);
  dxf.writeUcs(*dw);
  dw->tableAppid(1);
  dxf.writeAppid(*dw, "ACAD");
  dw->tableEnd();
  dxf.writeDimStyle(*dw, 1, 1, 1, 1, 1);
  dxf.writeBlockRecord(*dw);
  dw->tableEnd();
  dw->sectionEnd();
  dw->sectionBlocks();
  dxf.writeBlock(*dw, DL_BlockData("*Model_Space", 0, 0.0, 0.0, 0.0));
  dxf.writeEndBlock(*dw, "*Model_Space");
  dxf.writeBlock(*dw, DL_BlockData("*Paper_Space", 0, 0.0, 0.0, 0.0));
  dxf.writeEndBlock(*dw, "*Paper_Space");
  dxf.writeBlock(*dw, DL_BlockData("*Paper_Space0", 0, 0.0, 0.0, 0.0));
  dxf.writeEndBlock(*dw, "*Paper_Space0");
  dw->sectionEnd();
  dw->sectionEntities();
  const DL_Attributes walls(kWallLayer, 256, -1, "BYLAYER", 1.0), pins(kPinLayer, 256, -1, "BYLAYER", 1.0),
      link(kLinkLayer, 256, -1, "BYLAYER", 1.0);
  auto polyline = [&](const std::vector<Vec2>& pts, bool closed, const DL_Attributes& at) {
    dxf.writePolyline(*dw, DL_PolylineData(static_cast<int>(pts.size()), 0, 0, closed ? 1 : 0), at);
    for (const Vec2& v : pts) dxf.writeVertex(*dw, DL_VertexData(v.x, v.y, 0.0, 0.0));
    dxf.writePolylineEnd(*dw);
  };
  const Box box = cad_box(j);
  for (const Wall& w : j.walls) {
    if (w.closed) {
      const std::vector<Vec2> p = clip_polygon(w.points, box);
      if (!p.empty()) polyline(p, true, walls);
    } else {
      for (const auto& piece : clip_polyline(w.points, box)) polyline(piece, false, walls);
    }
  }
  // The pins and the link's outline at pose q (world frame).
  auto moving_link = [&](const Pose& q, const DL_Attributes& pin_at, const DL_Attributes& link_at) {
    std::vector<Vec2> centers;
    for (const Contact& c : j.contacts) {
      const Vec2 p = contact_world(c, q);
      dxf.writeCircle(*dw, DL_CircleData(p.x, p.y, 0.0, shape_outline(c.shape).radius), pin_at);
      centers.push_back(p);
    }
    if (centers.size() == 2) dxf.writeLine(*dw, DL_LineData(centers[0].x, centers[0].y, 0.0, centers[1].x, centers[1].y, 0.0), link_at);
    else if (centers.size() > 2) polyline(centers, true, link_at);
  };
  moving_link(Pose{}, pins, link);
  const DL_Attributes along(kPosesLayer, 256, -1, "BYLAYER", 1.0);
  for (const Pose& q : poses) moving_link(q, along, along);
  dw->sectionEnd();
  dxf.writeObjects(*dw);
  dxf.writeObjectsEnd(*dw);
  dw->dxfEOF();
  dw->close();
  std::ifstream in(tmp, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  if (!in.eof() && in.fail()) throw std::runtime_error("cannot read back " + tmp);
  return with_owner_handles(text);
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
