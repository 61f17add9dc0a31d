// CAD export (issue 5): the DXF written through dxflib reads back, through dxflib, with the same
// entities, layers and coordinates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include <unistd.h>

#include "geometry/angles.hpp"
#include "objectives/evaluate.hpp"
#include "cad/dxf_pairs.hpp"
#include "synth/io/geometry_file.hpp"
#include "cad/dxf_read.hpp"
#include "geometry/wall_piece.hpp"
#include "synth/io/input_error.hpp"
#include "cad/dxf_write.hpp"
#include "synth/joints/p2p2.hpp"
#include "synth/joints/registry.hpp"
#include "cli_run.hpp"
#include "worlds.hpp"

using namespace vj;
using namespace vj::test;

using vj::test::mm_p2p2;

TEST(Dxf, RoundTripOfWallsAndPins) {
  JointParams p = mm_p2p2();
  p.radii = {1.2, 0.9, 1.1, 1.0};
  const GeometryFile g = make_joint("P2P2", 1, p);
  const std::string path = (std::filesystem::temp_directory_path() / "vj_test_export.dxf").string();
  export_dxf(g.joint, path, "mm");
  const DxfContent d = read_dxf(path);
  EXPECT_NE(std::find(d.layers.begin(), d.layers.end(), "STATIONARY_LINK"), d.layers.end());
  EXPECT_NE(std::find(d.layers.begin(), d.layers.end(), "MOVING_LINK_PINS"), d.layers.end());
  EXPECT_NE(std::find(d.layers.begin(), d.layers.end(), "MOVING_LINK"), d.layers.end());
  // Each plate is one closed polyline, clipped to cad_box(): its vertices are in the box, and every
  // wall vertex inside the box is one of them (the clip keeps what is inside as it is).
  const Box box = cad_box(g.joint);
  std::vector<const DxfContent::Polyline*> plates;
  for (const auto& p : d.polylines)
    if (p.layer == "STATIONARY_LINK") plates.push_back(&p);
  ASSERT_EQ(plates.size(), g.joint.walls.size());
  for (std::size_t k = 0; k < plates.size(); ++k) {
    EXPECT_TRUE(plates[k]->closed);
    for (const Vec2& v : plates[k]->points) {
      EXPECT_TRUE(box.x.contains(v.x) && box.y.contains(v.y)) << v.x << ", " << v.y;
    }
    for (const Vec2& w : g.joint.walls[k].points) {
      if (!(box.x.contains(w.x) && box.y.contains(w.y))) continue;
      EXPECT_TRUE(std::any_of(plates[k]->points.begin(), plates[k]->points.end(),
                              [&](Vec2 v) { return std::fabs(v.x - w.x) < 1e-9 && std::fabs(v.y - w.y) < 1e-9; }))
          << "wall " << k << " vertex " << w.x << ", " << w.y;
    }
  }
  // The box holds the joint with room, and is far smaller than the walls' run (2.85 m of plate for
  // a 37 mm joint before, issue 13).
  EXPECT_LT(box.x.width(), 10.0 * 2.0 * 25.0);
  // The link's body: the pins' convex hull (here all four) grown round, two vertices a corner.
  const auto outline = std::find_if(d.polylines.begin(), d.polylines.end(), [](const auto& p) { return p.layer == "MOVING_LINK"; });
  ASSERT_NE(outline, d.polylines.end());
  EXPECT_TRUE(outline->closed);
  EXPECT_EQ(outline->points.size(), 2 * g.joint.contacts.size());
  ASSERT_EQ(d.circles.size(), g.joint.contacts.size());
  for (std::size_t i = 0; i < d.circles.size(); ++i) {
    EXPECT_EQ(d.circles[i].layer, "MOVING_LINK_PINS");
    EXPECT_NEAR(d.circles[i].center.x, g.joint.contacts[i].center.x, 1e-9);
    EXPECT_NEAR(d.circles[i].center.y, g.joint.contacts[i].center.y, 1e-9);
    EXPECT_NEAR(d.circles[i].radius, circle_radius(g.joint.contacts[i].shape), 1e-12);
  }
  std::filesystem::remove(path);
}

// The same geometry twice gives the same bytes (issue 11: the dimension style's reference to the
// text style, DXF group 340, was an uninitialised handle inside dxflib unless that style is named
// "Standard"), and that reference names the text style's own handle.
TEST(Dxf, ByteIdenticalForTheSameGeometry) {
  const GeometryFile g = make_joint("P2P2", 1, a2_params());
  const auto dir = std::filesystem::temp_directory_path();
  const std::string a = (dir / "vj_test_same_a.dxf").string(), b = (dir / "vj_test_same_b.dxf").string();
  export_dxf(g.joint, a, "mm");
  export_dxf(g.joint, b, "mm");
  auto bytes = [](const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string ta = bytes(a);
  EXPECT_TRUE(ta == bytes(b)) << "the two exports differ";  // not EXPECT_EQ: it would print both files
  // The STYLE entry's handle (group 5 after "STYLE" / "Standard") is what DIMSTYLE's 340 holds.
  const std::string entry = "  0\nSTYLE\n  5\n";  // the table's one entry, not the table
  const auto style = ta.find(entry);
  ASSERT_NE(style, std::string::npos);
  const auto h0 = style + entry.size(), h1 = ta.find('\n', h0);
  const std::string handle = ta.substr(h0, h1 - h0);
  const auto dim = ta.find("\nDIMSTYLE\n");
  ASSERT_NE(dim, std::string::npos);
  EXPECT_NE(ta.find("\n340\n" + handle + "\n", dim), std::string::npos) << "handle " << handle;
}

// $INSUNITS says the geometry's unit: 4 for millimetres, 0 when the geometry states none.
// The optional poses layer (issue 13): the link at each pose along the desired path, its pins where
// the moving frame puts them (a 60 deg joint's pose at x = 10 is at y = 10 tan 60), and nothing of
// it without poses.
TEST(Dxf, PosesAlongThePathOnTheirOwnLayer) {
  const GeometryFile g = make_joint("P2P2", 1, mm_p2p2());
  const std::string with = (std::filesystem::temp_directory_path() / "vj_test_poses.dxf").string();
  const std::string without = (std::filesystem::temp_directory_path() / "vj_test_no_poses.dxf").string();
  const std::vector<Pose> poses = {{-8.0, 0.0, 0.0}, {10.0, 10.0 * std::sqrt(3.0), 0.0}};
  export_dxf(g.joint, with, "mm", poses);
  export_dxf(g.joint, without, "mm");
  const DxfContent d = read_dxf(with), plain = read_dxf(without);
  EXPECT_NE(std::find(d.layers.begin(), d.layers.end(), "MOVING_LINK_POSES"), d.layers.end());
  EXPECT_EQ(std::find(plain.layers.begin(), plain.layers.end(), "MOVING_LINK_POSES"), plain.layers.end());
  std::vector<Vec2> centers;
  for (const auto& c : d.circles)
    if (c.layer == "MOVING_LINK_POSES") centers.push_back(c.center);
  ASSERT_EQ(centers.size(), poses.size() * g.joint.contacts.size());
  for (std::size_t k = 0; k < poses.size(); ++k)
    for (std::size_t i = 0; i < g.joint.contacts.size(); ++i) {
      const Vec2 want = g.joint.contacts[i].center + Vec2{poses[k].x, poses[k].y};
      EXPECT_NEAR(centers[k * g.joint.contacts.size() + i].x, want.x, 1e-9);
      EXPECT_NEAR(centers[k * g.joint.contacts.size() + i].y, want.y, 1e-9);
    }
  EXPECT_EQ(std::count_if(d.polylines.begin(), d.polylines.end(), [](const auto& p) { return p.layer == "MOVING_LINK_POSES" && p.closed; }),
            static_cast<long>(poses.size()));
  // everything else is as without poses
  EXPECT_EQ(std::count_if(d.circles.begin(), d.circles.end(), [](const auto& c) { return c.layer == "MOVING_LINK_PINS"; }),
            static_cast<long>(plain.circles.size()));
}

TEST(Dxf, InsunitsFollowsTheLengthUnit) {
  const GeometryFile g = make_joint("P2P2", 1, a2_params());
  const auto dir = std::filesystem::temp_directory_path();
  auto insunits = [&](const std::string& unit) {
    const std::string p = (dir / ("vj_test_units_" + (unit.empty() ? std::string("none") : unit) + ".dxf")).string();
    export_dxf(g.joint, p, unit);
    std::ifstream in(p);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const auto at = text.find("$INSUNITS\n 70\n");
    return at == std::string::npos ? -1 : std::atoi(text.c_str() + at + 14);
  };
  EXPECT_EQ(insunits("mm"), 4);
  EXPECT_EQ(insunits("in"), 1);
  EXPECT_EQ(insunits(""), 0);
}

// CAD in (issue 13): the DXF that export writes, read back as walls, evaluates to the same rotation
// as the geometry it came from (the plates are clipped to cad_box(), where the link never reaches).
TEST(DxfIn, AnExportedJointReadBackEvaluatesTheSame) {
  const GeometryFile g = make_joint("P2P2", 1, mm_p2p2());
  const std::string path = (std::filesystem::temp_directory_path() / "vj_test_cad_in.dxf").string();
  export_dxf(g.joint, path, "mm");
  const DxfWalls d = read_walls_dxf(path, "STATIONARY_LINK", 1e-6);
  EXPECT_EQ(d.length_unit, "mm");
  ASSERT_EQ(d.walls.size(), 2u);
  Joint back = g.joint;
  back.walls = d.walls;
  const Evaluation a = evaluate_exact(g.joint), b = evaluate_exact(back);
  EXPECT_NEAR(b.max_rotation, a.max_rotation, 1e-9);
  EXPECT_EQ(b.blocked, a.blocked);
}

// Lines joined into a closed plate (in any order and direction), an ARC and a bulge flattened
// within the chord tolerance: a DXF written by hand, not by our writer.
TEST(DxfIn, LinesArcsAndBulgesBecomeWalls) {
  auto line = [](double x1, double y1, double x2, double y2) {
    return "0\nLINE\n8\nWALLS\n10\n" + std::to_string(x1) + "\n20\n" + std::to_string(y1) + "\n11\n" + std::to_string(x2) +
           "\n21\n" + std::to_string(y2) + "\n";
  };
  std::string dxf = "0\nSECTION\n2\nHEADER\n9\n$INSUNITS\n70\n4\n0\nENDSEC\n0\nSECTION\n2\nENTITIES\n";
  dxf += line(0, 0, 4, 0) + line(4, 4, 4, 0) + line(0, 4, 0, 0) + line(4, 4, 0, 4);  // a square, shuffled
  dxf += "0\nARC\n8\nWALLS\n10\n10\n20\n0\n40\n2\n50\n0\n51\n90\n";                   // quarter circle r = 2 at (10, 0)
  dxf += "0\nLWPOLYLINE\n8\nWALLS\n90\n2\n70\n0\n10\n20\n20\n0\n42\n1\n10\n24\n20\n0\n";  // half circle r = 2 about (22, 0)
  dxf += "0\nLINE\n8\nOTHER\n10\n0\n20\n0\n11\n1\n21\n1\n0\nENDSEC\n0\nEOF\n";
  const std::string path = (std::filesystem::temp_directory_path() / "vj_test_hand.dxf").string();
  std::ofstream(path) << dxf;
  const double tol = 1e-3;
  const DxfWalls d = read_walls_dxf(path, "WALLS", tol);
  EXPECT_EQ(d.length_unit, "mm");
  EXPECT_EQ(d.entities, 6);
  ASSERT_EQ(d.walls.size(), 3u);
  int squares = 0;
  for (const Wall& w : d.walls) {
    if (w.closed) {
      ++squares;
      EXPECT_EQ(w.points.size(), 4u);
      continue;
    }
    // An arc of radius 2: every point on the circle, every chord's middle within tol of it.
    const Vec2 c = w.points.front().x < 15.0 ? Vec2{10, 0} : Vec2{22, 0};
    for (std::size_t k = 0; k < w.points.size(); ++k) {
      EXPECT_NEAR(norm(w.points[k] - c), 2.0, 1e-12);
      if (k + 1 < w.points.size()) {
        const double sag = 2.0 - norm(0.5 * (w.points[k] + w.points[k + 1]) - c);
        EXPECT_GE(sag, 0.0);
        EXPECT_LE(sag, tol * (1 + 1e-9));
      }
    }
    // As few chords as the tolerance allows: angle per chord 2 acos(1 - tol / r).
    const double sweep = w.points.front().x < 15.0 ? kPi / 2 : kPi;
    EXPECT_EQ(w.points.size(), static_cast<std::size_t>(std::ceil(sweep / (2.0 * std::acos(1.0 - tol / 2.0)))) + 1);
  }
  EXPECT_EQ(squares, 1);
  // A layer with nothing on it is named with the ones that have entities.
  try {
    read_walls_dxf(path, "NOPE", tol);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected one of the layers with entities: OTHER, WALLS"), std::string::npos) << e.what();
  }
}

// Drawings other programs made (tests/dxf_corpus/README.md: AutoCAD R12 to 2007, BricsCAD, a
// Leica laser meter, dxflib, binary DXF): each is read on every layer its entities name, with
// A.2's contacts. Each read gives walls or an InputError naming the file, nothing else (no
// signal, no other exception); a binary DXF says so; the R12 POLYLINEs that crashed main read.
TEST(DxfIn, EveryFileOfTheCorpusReadsOrIsRefusedByName) {
  namespace fs = std::filesystem;
  int files = 0, read_ok = 0, refused = 0;
  for (const auto& e : fs::directory_iterator(VJ_DXF_CORPUS)) {
    const std::string ext = e.path().extension().string();
    if (ext != ".dxf" && ext != ".DXF") continue;
    ++files;
    std::ifstream in(e.path(), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    std::vector<std::string> layers = {"STATIONARY_LINK"};
    try {
      for (const DxfPair& p : scan_dxf_pairs(text, e.path().string()))
        if (p.code == 8 && std::find(layers.begin(), layers.end(), p.value) == layers.end()) layers.push_back(p.value);
    } catch (const InputError& err) {
      EXPECT_NE(std::string(err.what()).find(e.path().string()), std::string::npos) << err.what();
    }
    for (const std::string& layer : layers) {
      try {
        const DxfWalls w = read_walls_dxf(e.path().string(), layer, 1e-3);
        EXPECT_FALSE(w.walls.empty()) << e.path() << " " << layer;
        Joint j = make_p2p2(a2_params()).joint;
        j.walls = w.walls;
        evaluate_exact(j);  // walls that read evaluate (any answer: these are not joints)
        ++read_ok;
      } catch (const InputError& err) {
        ++refused;
        EXPECT_EQ(std::string(err.what()).rfind(e.path().string(), 0), 0u) << "the message names the file: " << err.what();
        if (e.path().filename().string().rfind("bin_dxf", 0) == 0)
          EXPECT_NE(std::string(err.what()).find("a binary DXF; expected an ASCII DXF"), std::string::npos) << err.what();
      }
    }
  }
  EXPECT_GE(files, 20);
  EXPECT_GE(read_ok, 5);  // LINEs, LWPOLYLINEs and R12 POLYLINEs of other programs become walls
  EXPECT_GT(refused, 0);
  // The R12 2D POLYLINEs of a public corpus crashed main's reader (SIGSEGV). They are drawn in
  // tilted object coordinate systems (extrusion (0.0207, 0.324, 0.946)), not in the XY plane, so
  // they are refused by name: read as if flat they would be a different profile.
  try {
    read_walls_dxf(std::string(VJ_DXF_CORPUS) + "/POLI-ALL210_12.DXF", "T-2DPLINE-ALL", 1e-3);
    ADD_FAILURE() << "a tilted POLYLINE was read as a flat one";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("with extrusion (0.0207462, 0.323963, 0.945842); expected (0, 0, 1) or (0, 0, -1)"),
              std::string::npos) << e.what();
  }
}

namespace {
// A DXF of `entities` (the ENTITIES section's pairs), with the header's $INSUNITS 4 (mm).
std::string dxf_with(const std::string& entities) {
  return "0\nSECTION\n2\nHEADER\n9\n$INSUNITS\n70\n4\n0\nENDSEC\n0\nSECTION\n2\nENTITIES\n" + entities + "0\nENDSEC\n0\nEOF\n";
}
std::string refusal(const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / ("vj_dxf_hostile_" + std::to_string(::getpid()) + ".dxf")).string();
  std::ofstream(path, std::ios::binary) << text;
  try {
    read_walls_dxf(path, "0", 1e-3);
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}
}  // namespace

// Issue 21, item 4, and issue 26's reader errors: every hostile DXF main hung on, crashed on,
// allocated for or read wrong is refused by name, before dxflib reads it.
TEST(DxfIn, HostileFilesAreRefusedBeforeAnyWork) {
  const std::string line = "0\nLINE\n8\n0\n10\n0\n20\n0\n11\n1\n21\n0\n";
  EXPECT_EQ(refusal(dxf_with(line + "0\nLINE\n8\n0\n10\n1\n20\n0\n11\n1\n21\n1\n")), "");  // the reference: it reads
  // A 1e20-degree arc: main's `while (sweep <= 0) sweep += 360` never ended.
  EXPECT_NE(refusal(dxf_with("0\nARC\n8\n0\n10\n0\n20\n0\n40\n1\n50\n1e20\n51\n0\n")).find("expected angles within +-1e6 degrees"),
            std::string::npos);
  // A 118-byte-sized file announcing a billion vertices: dxflib allocated 32 GB for them.
  EXPECT_NE(refusal(dxf_with("0\nLWPOLYLINE\n8\n0\n90\n1000000000\n70\n1\n10\n0\n20\n0\n")).find("announces 1000000000 vertices (group 90) and gives 1"),
            std::string::npos);
  // nan, inf and text in a coordinate were read as 0, with exit 0.
  for (const char* bad : {"nan", "inf", "1e400", "1O", "", "0x10"})
    EXPECT_NE(refusal(dxf_with("0\nLINE\n8\n0\n10\n" + std::string(bad) + "\n20\n0\n11\n1\n21\n0\n")).find("group 10 value"), std::string::npos) << bad;
  EXPECT_NE(refusal(dxf_with("0\nLWPOLYLINE\n8\n0\n90\n2.5\n")).find("group 90 value \"2.5\"; expected an integer"), std::string::npos);
  // Truncated, binary, DWG, NUL, a line too long for dxflib's buffer, no DXF at all.
  const std::string whole = dxf_with(line);
  EXPECT_NE(refusal(whole.substr(0, whole.size() - 6)).find("truncated"), std::string::npos);
  EXPECT_NE(refusal(whole.substr(0, whole.find("21\n0\n") + 3)).find("has no value: the file is truncated"), std::string::npos);
  EXPECT_NE(refusal(std::string("AutoCAD Binary DXF\r\n\x1a\0", 22) + "x").find("a binary DXF"), std::string::npos);
  EXPECT_NE(refusal("AC1015\0\0\0rest").find("a DWG drawing"), std::string::npos);
  EXPECT_NE(refusal(dxf_with(std::string("999\nab\0cd\n", 10) + line)).find("a NUL byte"), std::string::npos);
  EXPECT_NE(refusal(dxf_with("999\n" + std::string(5000, 'x') + "\n" + line)).find("5000 characters; expected at most 1023"), std::string::npos);
  EXPECT_NE(refusal("hello\nworld\n").find("group code \"hello\"; expected an integer from -5 to 1071"), std::string::npos);
  // An R12 POLYLINE: its VERTEX entities run to SEQEND (main closed it at once, then crashed).
  const std::string r12 = "0\nPOLYLINE\n8\n0\n66\n1\n70\n1\n0\nVERTEX\n8\n0\n10\n0\n20\n0\n0\nVERTEX\n8\n0\n10\n2\n20\n0\n"
                          "0\nVERTEX\n8\n0\n10\n2\n20\n1\n0\nVERTEX\n8\n0\n10\n0\n20\n1\n0\nSEQEND\n8\n0\n";
  EXPECT_EQ(refusal(dxf_with(r12)), "");
  // An arc that would flatten past the wall points' limit is refused before its points are made.
  EXPECT_NE(refusal(dxf_with("0\nARC\n8\n0\n10\n0\n20\n0\n40\n1e8\n50\n0\n51\n359\n")).find("wall points"), std::string::npos);
  // A wavy plate of 19,000 vertices in one LWPOLYLINE is within the limit of 20,000 wall points
  // (its vertices were counted twice, as read and as flattened: refused, "more than 20000 wall
  // points"); 20,001 are refused as they are read.
  auto wavy_plate = [](int n) {
    std::string e = "0\nLWPOLYLINE\n8\n0\n90\n" + std::to_string(n + 2) + "\n70\n1\n";
    for (int k = 0; k < n; ++k) e += "10\n" + std::to_string(0.001 * k) + "\n20\n" + std::to_string(k % 7 == 0 ? 0.0 : -0.001) + "\n";
    return e + "10\n" + std::to_string(0.001 * (n - 1)) + "\n20\n-5\n10\n0\n20\n-5\n";
  };
  EXPECT_EQ(refusal(dxf_with(wavy_plate(19000))), "");
  EXPECT_NE(refusal(dxf_with(wavy_plate(19999))).find("more than 20000 polyline vertices and spline control points"), std::string::npos);
  EXPECT_THROW(read_walls_dxf("/dev/null", "0", 0.0), InputError);  // --chord-tol 0
}

// Pieces are chained through a hash of their ends: 20,000 LINEs of a polygon, given in a shuffled
// order and either way round, become the one closed plate they draw.
TEST(DxfIn, ManyShuffledLinesChainIntoOnePlate) {
  const int n = 4000;
  std::vector<std::string> lines;
  for (int k = 0; k < n; ++k) {
    const double a0 = 2 * kPi * k / n, a1 = 2 * kPi * (k + 1) / n;
    char b[400];
    const bool flip = k % 3 == 0;
    const double x0 = 10 * std::cos(flip ? a1 : a0), y0 = 10 * std::sin(flip ? a1 : a0);
    const double x1 = 10 * std::cos(flip ? a0 : a1), y1 = 10 * std::sin(flip ? a0 : a1);
    std::snprintf(b, sizeof b, "0\nLINE\n8\n0\n10\n%.17g\n20\n%.17g\n11\n%.17g\n21\n%.17g\n", x0, y0, x1, y1);
    lines.push_back(b);
  }
  std::mt19937 rng(3);
  std::shuffle(lines.begin(), lines.end(), rng);
  std::string body;
  for (const std::string& l : lines) body += l;
  const std::string path = (std::filesystem::temp_directory_path() / ("vj_dxf_chain_" + std::to_string(::getpid()) + ".dxf")).string();
  std::ofstream(path, std::ios::binary) << dxf_with(body);
  const DxfWalls w = read_walls_dxf(path, "0", 1e-3);
  ASSERT_EQ(w.walls.size(), 1u);
  EXPECT_TRUE(w.walls[0].closed);
  EXPECT_EQ(w.walls[0].points.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(w.length_unit, "mm");
}

namespace {
DxfWalls walls_of(const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / ("vj_dxf_drawn_" + std::to_string(::getpid()) + ".dxf")).string();
  std::ofstream(path, std::ios::binary) << text;
  return read_walls_dxf(path, "0", 1e-4);
}
}  // namespace

// Issue 26, item 1 (in part): what is drawn, as drawn. A block definition never inserted and a
// paper-space LINE are not walls (main read both as walls: BLOCKED); an ARC with extrusion
// (0, 0, -1) is the mirror image of its OCS numbers (main read it unmirrored); what is not read is
// named (a POINT on the layer, a chain that does not close).
TEST(DxfIn, WhatIsDrawnIsReadAsDrawnAndWhatIsNotReadIsNamed) {
  const std::string square = "0\nLWPOLYLINE\n8\n0\n90\n4\n70\n1\n10\n0\n20\n0\n10\n2\n20\n0\n10\n2\n20\n1\n10\n0\n20\n1\n";
  const DxfWalls plain = walls_of(dxf_with(square));
  ASSERT_EQ(plain.walls.size(), 1u);
  EXPECT_TRUE(plain.warnings.empty());
  // A block definition (BLOCKS section) with a LINE through the square, never inserted; a LINE in paper space.
  const std::string blocks = "0\nSECTION\n2\nBLOCKS\n0\nBLOCK\n8\n0\n2\nPIN\n70\n0\n10\n0\n20\n0\n0\nLINE\n8\n0\n10\n-5\n20\n0.5\n11\n5\n21\n0.5\n"
                             "0\nENDBLK\n8\n0\n0\nENDSEC\n";
  std::string with_block = dxf_with(square + "0\nLINE\n8\n0\n67\n1\n10\n-5\n20\n0.5\n11\n5\n21\n0.5\n");
  with_block.insert(with_block.find("0\nSECTION\n2\nENTITIES"), blocks);
  const DxfWalls drawn = walls_of(with_block);
  ASSERT_EQ(drawn.walls.size(), 1u) << "the block's LINE or the paper-space LINE was read as a wall";
  ASSERT_EQ(drawn.walls[0].points.size(), plain.walls[0].points.size());
  for (std::size_t k = 0; k < plain.walls[0].points.size(); ++k) {
    EXPECT_EQ(drawn.walls[0].points[k].x, plain.walls[0].points[k].x);
    EXPECT_EQ(drawn.walls[0].points[k].y, plain.walls[0].points[k].y);
  }
  // A mirrored ARC: centre (-1, 0) and 0..90 degrees in its OCS is, in the world, the arc about
  // (1, 0) from 90 to 180 degrees.
  const DxfWalls mirrored = walls_of(dxf_with("0\nARC\n8\n0\n10\n-1\n20\n0\n40\n1\n50\n0\n51\n90\n210\n0\n220\n0\n230\n-1\n"));
  const DxfWalls world = walls_of(dxf_with("0\nARC\n8\n0\n10\n1\n20\n0\n40\n1\n50\n90\n51\n180\n"));
  ASSERT_EQ(mirrored.walls.size(), 1u);
  ASSERT_EQ(mirrored.walls[0].points.size(), world.walls[0].points.size());
  for (std::size_t k = 0; k < world.walls[0].points.size(); ++k) {
    const Vec2 a = mirrored.walls[0].points[k], b = world.walls[0].points[world.walls[0].points.size() - 1 - k];
    const Vec2 c = world.walls[0].points[k];
    EXPECT_LT(std::min(std::hypot(a.x - b.x, a.y - b.y), std::hypot(a.x - c.x, a.y - c.y)), 1e-12) << k;
  }
  EXPECT_NEAR(mirrored.walls[0].points.front().x + mirrored.walls[0].points.back().x, 1.0, 1e-12);  // (0,0)..(1,1) or back
  // A POINT on the layer and a chain that does not close are named.
  const DxfWalls named = walls_of(dxf_with("0\nLINE\n8\n0\n5\n2A\n10\n0\n20\n0\n11\n1\n21\n0\n0\nPOINT\n8\n0\n5\n2B\n10\n5\n20\n5\n"));
  ASSERT_EQ(named.warnings.size(), 2u) << ::testing::PrintToString(named.warnings);
  EXPECT_NE(named.warnings[0].find("1 POINT (handle 2B) on layer \"0\" not read"), std::string::npos) << named.warnings[0];
  EXPECT_NE(named.warnings[1].find("an open wall of 2 points on layer \"0\", from (0, 0) to (1, 0)"), std::string::npos) << named.warnings[1];
}

// `eval --walls-dxf` says what it did not read (warning: lines, walls_dxf_warnings in --json);
// --strict makes each an error, exit 2, before any work.
TEST(DxfIn, EvalWarnsAndStrictRefuses) {
  namespace fs = std::filesystem;
  const fs::path d = vj::test::scratch_dir("vj_dxf_cli", "strict");
  ASSERT_EQ(vj::test::run_vjsynth("geometry P2P2 -o " + (d / "a2.json").string(), nullptr, "vj_dxf_cli"), 0);
  ASSERT_EQ(vj::test::run_vjsynth("export " + (d / "a2.json").string() + " --dxf " + (d / "a2.dxf").string(), nullptr, "vj_dxf_cli"), 0);
  std::ifstream in(d / "a2.dxf");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string circle = "0\nPOINT\n5\nF00\n8\nSTATIONARY_LINK\n10\n30\n20\n30\n";
  text.insert(text.find("  0\nENDSEC", text.find("ENTITIES")), circle);  // dxflib pads its group codes
  std::ofstream(d / "holes.dxf") << text;
  std::string out;
  const std::string eval = "eval " + (d / "a2.json").string() + " --walls-dxf " + (d / "holes.dxf").string();
  EXPECT_EQ(vj::test::run_vjsynth(eval + " --no-reachable", &out, "vj_dxf_cli"), 0) << out;
  EXPECT_NE(out.find("warning: " + (d / "holes.dxf").string() + ": 1 POINT (handle F00) on layer \"STATIONARY_LINK\" not read"),
            std::string::npos) << out;
  EXPECT_EQ(vj::test::run_vjsynth(eval + " --no-reachable --json", &out, "vj_dxf_cli"), 0) << out;
  EXPECT_NE(out.find("\"walls_dxf_warnings\": ["), std::string::npos) << out;
  EXPECT_EQ(vj::test::run_vjsynth(eval + " --strict", &out, "vj_dxf_cli"), 2) << out;
  EXPECT_NE(out.find("error: " + (d / "holes.dxf").string() + ": 1 POINT"), std::string::npos) << out;
  EXPECT_EQ(out.find("slice measure"), std::string::npos) << "refused before any work\n" << out;
  EXPECT_EQ(vj::test::run_vjsynth("eval " + (d / "a2.json").string() + " --walls-dxf " + (d / "a2.dxf").string() + " --strict --no-reachable",
                                  &out, "vj_dxf_cli"),
            0)
      << "vjsynth's own export reads with nothing left out\n" << out;
}

// Issue 26, item 2 (units): a drawing and a geometry file that state different units are
// converted, not refused: a mm joint exported in inches and read back evaluates as its mm export
// does; --units none on a file in mm is an error; a drawing that states no unit is named.
TEST(DxfIn, UnitsAreConvertedWhenBothSidesStateThem) {
  namespace fs = std::filesystem;
  const fs::path d = vj::test::scratch_dir("vj_dxf_cli", "units");
  nlohmann::json g = geometry_to_json(make_p2p2(a2_params()));
  g["units"] = {{"length", "mm"}};
  std::ofstream(d / "mm.json") << g.dump();
  const std::string file = (d / "mm.json").string();
  std::string out;
  ASSERT_EQ(vj::test::run_vjsynth("export " + file + " --dxf " + (d / "mm.dxf").string(), &out, "vj_dxf_cli"), 0) << out;
  ASSERT_EQ(vj::test::run_vjsynth("export " + file + " --dxf " + (d / "in.dxf").string() + " --units in", &out, "vj_dxf_cli"), 0) << out;
  EXPECT_NE(out.find("lengths converted from mm to in, times 0.0393700787402"), std::string::npos) << out;
  const DxfContent in = read_dxf((d / "in.dxf").string());
  ASSERT_FALSE(in.circles.empty());
  EXPECT_NEAR(in.circles[0].radius, 0.1 / 25.4, 1e-15);  // A.2's pins, r = 0.1 mm
  auto rotation = [&](const std::string& dxf) {
    EXPECT_EQ(vj::test::run_vjsynth("eval " + file + " --walls-dxf " + dxf + " --no-reachable --json", &out, "vj_dxf_cli"), 0) << out;
    const auto at = out.find("\"max_undesired_rotation_rad\": ");
    return at == std::string::npos ? -1.0 : std::stod(out.substr(at + 30));
  };
  const double mm = rotation((d / "mm.dxf").string()), inch = rotation((d / "in.dxf").string());
  EXPECT_NE(out.find("note: " + (d / "in.dxf").string() + ": walls converted from in ($INSUNITS) to mm"), std::string::npos) << out;
  EXPECT_GT(mm, 0.04);
  EXPECT_NEAR(inch, mm, 1e-7);  // the slice measure's stated accuracy: the inch file's last digits differ (2.5e-9 rad here)
  EXPECT_EQ(vj::test::run_vjsynth("export " + file + " --dxf " + (d / "x.dxf").string() + " --units none", &out, "vj_dxf_cli"), 2);
  EXPECT_NE(out.find("--units: " + file + " states its lengths in mm, got --units none"), std::string::npos) << out;
  // The same drawing with $INSUNITS taken out: read in the geometry's mm, and said.
  std::ifstream is(d / "mm.dxf");
  std::string text((std::istreambuf_iterator<char>(is)), {});
  text.replace(text.find("$INSUNITS\n 70\n4\n"), 16, "$INSUNITS\n 70\n0\n");
  std::ofstream(d / "none.dxf") << text;
  EXPECT_NEAR(rotation((d / "none.dxf").string()), mm, 1e-15);
  EXPECT_NE(out.find("states no length unit ($INSUNITS 0 or absent); its numbers are read as mm"), std::string::npos) << out;
}

// Issue 26, item 1 (INSERTs): a block is drawn where, and as, an INSERT places it: translated,
// rotated, scaled, mirrored, nested, as a MINSERT array; its layer-0 entities take the INSERT's
// layer; an undefined block is named; a block that inserts itself is refused.
TEST(DxfIn, InsertsDrawTheirBlocksWithTheirFullTransform) {
  const std::string square = "0\nLWPOLYLINE\n8\n0\n90\n4\n70\n1\n10\n1\n20\n1\n10\n3\n20\n1\n10\n3\n20\n2\n10\n1\n20\n2\n";
  auto with_blocks = [](const std::string& blocks, const std::string& entities) {
    std::string t = dxf_with(entities);
    t.insert(t.find("0\nSECTION\n2\nENTITIES"), "0\nSECTION\n2\nBLOCKS\n" + blocks + "0\nENDSEC\n");
    return t;
  };
  const std::string plate = "0\nBLOCK\n8\n0\n2\nPLATE\n70\n0\n10\n1\n20\n1\n" + square + "0\nENDBLK\n8\n0\n";
  // At (10, 5), rotated 90 degrees, scaled 2: block point p goes to (10, 5) + R90 (2 (p - (1, 1))).
  const DxfWalls w = walls_of(with_blocks(plate, "0\nINSERT\n8\n0\n2\nPLATE\n10\n10\n20\n5\n41\n2\n42\n2\n50\n90\n"));
  ASSERT_EQ(w.walls.size(), 1u) << ::testing::PrintToString(w.warnings);
  EXPECT_TRUE(w.walls[0].closed);
  const std::vector<Vec2> want = {{10, 5}, {10, 9}, {8, 9}, {8, 5}};  // (1,1) (3,1) (3,2) (1,2) placed
  ASSERT_EQ(w.walls[0].points.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) {
    EXPECT_NEAR(w.walls[0].points[k].x, want[k].x, 1e-12) << k;
    EXPECT_NEAR(w.walls[0].points[k].y, want[k].y, 1e-12) << k;
  }
  // A MINSERT of 3 columns 10 apart, nested in another block, inserted mirrored (extrusion 0,0,-1).
  const std::string row = "0\nBLOCK\n8\n0\n2\nROW\n70\n0\n10\n0\n20\n0\n0\nINSERT\n8\n0\n2\nPLATE\n10\n0\n20\n0\n70\n3\n71\n1\n44\n10\n0\nENDBLK\n8\n0\n";
  const DxfWalls arr = walls_of(with_blocks(plate + row, "0\nINSERT\n8\n0\n2\nROW\n10\n-100\n20\n0\n210\n0\n220\n0\n230\n-1\n"));
  ASSERT_EQ(arr.walls.size(), 3u) << ::testing::PrintToString(arr.warnings);
  double xmin = 1e9, xmax = -1e9;
  for (const Wall& wall : arr.walls)
    for (const Vec2& p : wall.points) xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
  EXPECT_NEAR(xmin, 100.0 - 22.0, 1e-12);  // OCS x in [100, 122] (copies at 0, 10, 20, 2 wide) is world -x
  EXPECT_NEAR(xmax, 100.0, 1e-12);
  // Layer 0 in a block takes the INSERT's layer: inserted on layer "OTHER", nothing is on "0".
  EXPECT_THROW(walls_of(with_blocks(plate, "0\nINSERT\n8\nOTHER\n2\nPLATE\n10\n0\n20\n0\n")), InputError);
  // An undefined block is named; a block inserting itself is refused.
  const DxfWalls undefined = walls_of(with_blocks(plate, square + "0\nINSERT\n8\n0\n2\nNOPE\n10\n0\n20\n0\n"));
  ASSERT_FALSE(undefined.warnings.empty());
  EXPECT_NE(undefined.warnings.back().find("an INSERT of block \"NOPE\", which the file does not define"), std::string::npos);
  const std::string self = "0\nBLOCK\n8\n0\n2\nSELF\n70\n0\n10\n0\n20\n0\n0\nINSERT\n8\n0\n2\nSELF\n10\n1\n20\n0\n" + square + "0\nENDBLK\n8\n0\n";
  EXPECT_NE(refusal(with_blocks(self, "0\nINSERT\n8\n0\n2\nSELF\n10\n0\n20\n0\n")).find("blocks nested more than 16 deep"), std::string::npos);
}

// The row: the A.2 joint's plate drawn as a block about its own base point and INSERTed
// at an offset reads as the plate itself (main: UNCONSTRAINED).
TEST(DxfIn, APlateDrawnAsABlockReadsAsThePlate) {
  namespace fs = std::filesystem;
  Joint j = make_p2p2(a2_params()).joint;
  const double dx = 7.25, dy = -3.5;
  auto poly = [](const Wall& w, Vec2 shift) {
    std::string s = "0\nLWPOLYLINE\n8\n0\n90\n" + std::to_string(w.points.size()) + "\n70\n" + (w.closed ? "1" : "0") + "\n";
    char b[200];
    for (const Vec2& p : w.points) {
      std::snprintf(b, sizeof b, "10\n%.17g\n20\n%.17g\n", p.x - shift.x, p.y - shift.y);
      s += b;
    }
    return s;
  };
  std::string ents = poly(j.walls[1], {0, 0});
  char ins[200];
  std::snprintf(ins, sizeof ins, "0\nINSERT\n8\n0\n2\nUPPER\n10\n%.17g\n20\n%.17g\n", dx, dy);
  std::string t = dxf_with(ents + ins);
  t.insert(t.find("0\nSECTION\n2\nENTITIES"),
           "0\nSECTION\n2\nBLOCKS\n0\nBLOCK\n8\n0\n2\nUPPER\n70\n0\n10\n0\n20\n0\n" + poly(j.walls[0], {dx, dy}) + "0\nENDBLK\n8\n0\n0\nENDSEC\n");
  Joint back = j;
  back.walls = walls_of(t).walls;
  ASSERT_EQ(back.walls.size(), 2u);
  EXPECT_NEAR(evaluate_exact(back).max_rotation, evaluate_exact(j).max_rotation, 1e-9);
}

namespace {
// The problems read_walls_dxf reports for `text` read with --layer `layer` ("" when it reads).
std::string read_problems(const std::string& text, const std::string& layer) {
  const std::string path = (std::filesystem::temp_directory_path() / ("vj_dxf_names_" + std::to_string(::getpid()) + ".dxf")).string();
  std::ofstream(path, std::ios::binary) << text;
  try {
    read_walls_dxf(path, layer, 1e-3);
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}
// A drawing of one closed square on `layer`, with $ACADVER and $DWGCODEPAGE as given ("" leaves one out).
std::string named_drawing(const std::string& version, const std::string& page, const std::string& layer) {
  std::string header = "0\nSECTION\n2\nHEADER\n";
  if (!version.empty()) header += "9\n$ACADVER\n1\n" + version + "\n";
  if (!page.empty()) header += "9\n$DWGCODEPAGE\n3\n" + page + "\n";
  header += "9\n$INSUNITS\n70\n4\n0\nENDSEC\n";
  std::string square;
  const double p[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  for (int k = 0; k < 4; ++k)
    square += "0\nLINE\n8\n" + layer + "\n10\n" + std::to_string(p[k][0]) + "\n20\n" + std::to_string(p[k][1]) + "\n11\n" +
              std::to_string(p[k + 1][0]) + "\n21\n" + std::to_string(p[k + 1][1]) + "\n";
  return header + "0\nSECTION\n2\nENTITIES\n" + square + "0\nENDSEC\n0\nEOF\n";
}
}  // namespace

// Names as the drawing writes them (cad/dxf_text.hpp; issue 26: a layer name in a legacy code
// page printed as raw bytes and could not be named with --layer). ezdxf's corpus file ASCII_R12.dxf
// (an R12 drawing that names no code page) has its layer "\U+039B\U+0391\U+0393\U+0395\U+03A1" and
// then "ÄÜÖ" in Windows-1252 bytes: read as "ΛΑΓΕΡÄÜÖ", listed so, and found by that name.
TEST(DxfIn, NamesAreReadInTheDrawingsOwnCodePage) {
  const std::string corpus = std::string(VJ_DXF_CORPUS) + "/ASCII_R12.dxf";
  const std::string greek = "\u039B\u0391\u0393\u0395\u03A1\u00C4\u00DC\u00D6";
  try {
    read_walls_dxf(corpus, "NOPE", 1e-3);
    ADD_FAILURE() << "a layer that is not there was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected one of the layers with entities: " + greek), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(read_walls_dxf(corpus, greek, 1e-3));  // the layer is found by its name
  // Windows-1252 (named, or the default for a drawing that names none), and AutoCAD's \U+ escape.
  const std::string uber_1252 = "\xFC" "ber", uber = "\u00FC" "ber";
  EXPECT_EQ(read_problems(named_drawing("AC1015", "ANSI_1252", uber_1252), uber), "");
  EXPECT_EQ(read_problems(named_drawing("AC1009", "", uber_1252), uber), "");
  EXPECT_EQ(read_problems(named_drawing("AC1015", "ANSI_1252", "\\U+00FCber"), uber), "");
  EXPECT_EQ(read_problems(named_drawing("AC1024", "ANSI_1252", uber), uber), "");  // 2010: UTF-8
  // What cannot be read exactly is refused, by line and group.
  EXPECT_NE(read_problems(named_drawing("AC1015", "ANSI_932", "\x83\x8C\x83\x43\x83\x84"), "x")
                .find("group 8: text in code page ANSI_932, which vjsynth does not decode"),
            std::string::npos);
  EXPECT_NE(read_problems(named_drawing("AC1024", "ANSI_1252", uber_1252), uber).find("group 8: text that is not UTF-8"),
            std::string::npos);
  EXPECT_NE(read_problems(named_drawing("AC1015", "ANSI_1252", "\x81"), "x").find("a byte that code page ANSI_1252 has no character for"),
            std::string::npos);
  // An ASCII name in any code page reads: nothing to decode.
  EXPECT_EQ(read_problems(named_drawing("AC1015", "ANSI_932", "PLATE"), "PLATE"), "");
}

// Arcs kept as arcs (DxfReadOptions::arcs, as for circle contacts) through an INSERT that rotates,
// scales and mirrors them, and an ARC longer than a half circle: every point of the arcs read (as
// chords within 1e-8) lies within 1.1e-6 of what the same drawing read as chords within 1e-6 gives
// (the flattening path, an independent reading: every point of a curve within 1e-6 of its chords),
// and each bulge is within a half circle. An arc turned the wrong way misses by its sagitta.
TEST(DxfIn, ArcsKeptThroughAMirroredInsertTurnAsDrawn) {
  // A closed polyline with a bulge of 0.5 and one of -0.3, and an ARC of 200 degrees, in a block.
  const std::string poly = "0\nLWPOLYLINE\n8\n0\n90\n4\n70\n1\n10\n1\n20\n1\n10\n3\n20\n1\n42\n0.5\n10\n3\n20\n2\n10\n1\n20\n2\n42\n-0.3\n";
  const std::string arc = "0\nARC\n8\n0\n10\n5\n20\n5\n40\n1\n50\n0\n51\n200\n";
  const std::string block = "0\nBLOCK\n8\n0\n2\nB\n70\n0\n10\n0\n20\n0\n" + poly + arc + "0\nENDBLK\n8\n0\n";
  std::string text = dxf_with("0\nINSERT\n8\n0\n2\nB\n10\n4\n20\n-3\n41\n2\n42\n2\n50\n30\n210\n0\n220\n0\n230\n-1\n");
  text.insert(text.find("0\nSECTION\n2\nENTITIES"), "0\nSECTION\n2\nBLOCKS\n" + block + "0\nENDSEC\n");
  const std::string path = (std::filesystem::temp_directory_path() / ("vj_dxf_arcs_" + std::to_string(::getpid()) + ".dxf")).string();
  std::ofstream(path, std::ios::binary) << text;
  DxfReadOptions o;
  o.layer = "0";
  o.chord_tol = 1e-6;
  const DxfWalls chords = read_walls_dxf(path, o);
  o.arcs = true;
  const DxfWalls arcs = read_walls_dxf(path, o);
  ASSERT_EQ(arcs.walls.size(), 2u);
  ASSERT_EQ(chords.walls.size(), 2u);
  int with_arcs = 0;
  for (const Wall& w : arcs.walls) {
    with_arcs += w.has_arcs();
    ASSERT_TRUE(!w.has_arcs() || w.bulges.size() == w.edge_count());
    for (double b : w.bulges) EXPECT_LE(std::fabs(b), 1.0);
  }
  EXPECT_EQ(with_arcs, 2);
  EXPECT_EQ(arcs.deviation, 0.0);  // lines and arcs: read exactly
  auto distance_to = [](Vec2 p, const std::vector<Wall>& walls) {
    double d = kInf;
    for (const Wall& w : walls)
      for (std::size_t e = 0; e < w.edge_count(); ++e) d = std::min(d, point_segment_distance(p, w.edge_start(e), w.edge_end(e)).distance);
    return d;
  };
  double worst = 0.0;
  std::size_t points = 0;
  for (const Wall& w : arcs.walls)
    for (const Vec2& p : flattened(w, 1e-8).points) worst = std::max(worst, distance_to(p, chords.walls)), ++points;
  EXPECT_GT(points, 100u);
  EXPECT_LT(worst, 1.1e-6);
}
