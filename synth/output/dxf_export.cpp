#include "synth/output/dxf_export.hpp"

#include "synth/io/atomic_file.hpp"

#include <cstdio>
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
};
}  // namespace

void export_dxf(const Joint& j, const std::string& path, const std::string& length_unit) {
  // $INSUNITS codes (AutoCAD's DXF reference): 1 inches, 4 millimetres, 5 centimetres, 6 metres.
  const int insunits = length_unit == "mm" ? 4 : length_unit == "cm" ? 5 : length_unit == "m" ? 6 : length_unit == "in" ? 1 : 0;
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  const std::string tmp = temporary_name(path);
  register_temporary(tmp);
  struct Unlist {
    std::string p;
    ~Unlist() { unregister_temporary(p); }
  } unlist{tmp};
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
  dw->tableLayers(3);
  dxf.writeLayer(*dw, DL_LayerData("0", 0), DL_Attributes("", DL_Codes::black, 100, "CONTINUOUS", 1.0));
  dxf.writeLayer(*dw, DL_LayerData(kWallLayer, 0), DL_Attributes("", DL_Codes::black, 100, "CONTINUOUS", 1.0));
  dxf.writeLayer(*dw, DL_LayerData(kPinLayer, 0), DL_Attributes("", DL_Codes::red, 100, "CONTINUOUS", 1.0));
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
  const DL_Attributes walls(kWallLayer, 256, -1, "BYLAYER", 1.0), pins(kPinLayer, 256, -1, "BYLAYER", 1.0);
  for (const Wall& w : j.walls)
    for (std::size_t e = 0; e < w.edge_count(); ++e) {
      const Vec2 a = w.edge_start(e), b = w.edge_end(e);
      dxf.writeLine(*dw, DL_LineData(a.x, a.y, 0.0, b.x, b.y, 0.0), walls);
    }
  for (const Contact& c : j.contacts) dxf.writeCircle(*dw, DL_CircleData(c.center.x, c.center.y, 0.0, shape_outline(c.shape).radius), pins);
  dw->sectionEnd();
  dxf.writeObjects(*dw);
  dxf.writeObjectsEnd(*dw);
  dw->dxfEOF();
  dw->close();
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot rename into " + path + ": " + why);
  }
}

DxfContent read_dxf(const std::string& path) {
  Reader r;
  DL_Dxf dxf;
  if (!dxf.in(path, &r)) throw std::runtime_error("cannot read DXF " + path);
  return r.content;
}

}  // namespace vj
