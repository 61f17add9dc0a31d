#include "synth/io/dxf_walls.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>

#include "geometry/angles.hpp"
#include "geometry/collinear.hpp"
#include "synth/io/geometry_file.hpp"
#include "synth/io/input_error.hpp"

namespace vj {

std::vector<Vec2> flatten_arc(Vec2 c, double r, double a0, double s, double chord_tol) {
  // A chord of angle phi stays within r (1 - cos(phi / 2)) of its arc.
  const double phi = chord_tol < r ? 2.0 * std::acos(1.0 - chord_tol / r) : kPi / 2;
  const int n = std::max(1, static_cast<int>(std::ceil(std::fabs(s) / std::min(phi, kPi / 2))));
  std::vector<Vec2> pts;
  for (int k = 0; k <= n; ++k) {
    const double a = a0 + s * k / n;
    pts.push_back(c + r * Vec2{std::cos(a), std::sin(a)});
  }
  return pts;
}

namespace {

struct Piece {
  std::vector<Vec2> points;
  bool closed = false;
};

class WallReader : public DL_CreationAdapter {
 public:
  WallReader(std::string layer, double tol) : layer_(std::move(layer)), tol_(tol) {}
  std::vector<Piece> pieces;
  std::set<std::string> layers_seen;
  int insunits = 0, entities = 0;

  void setVariableInt(const std::string& key, int value, int) override {
    if (key == "$INSUNITS") insunits = value;
  }
  void addLine(const DL_LineData& d) override {
    if (!mine()) return;
    ++entities;
    pieces.push_back({{{d.x1, d.y1}, {d.x2, d.y2}}, false});
  }
  void addArc(const DL_ArcData& d) override {
    if (!mine()) return;
    ++entities;
    double sweep = d.angle2 - d.angle1;  // degrees, counter-clockwise
    while (sweep <= 0.0) sweep += 360.0;
    pieces.push_back({flatten_arc({d.cx, d.cy}, d.radius, d.angle1 * kDegToRad, sweep * kDegToRad, tol_), false});
  }
  void addPolyline(const DL_PolylineData& d) override {
    in_polyline_ = mine();
    if (!in_polyline_) return;
    ++entities;
    vertices_.clear();
    closed_ = (d.flags & 1) != 0;
    expected_ = static_cast<int>(d.number);
    if (expected_ <= 0) end_polyline();
  }
  void addVertex(const DL_VertexData& d) override {
    if (!in_polyline_) return;
    vertices_.push_back({{d.x, d.y}, d.bulge});
    if (static_cast<int>(vertices_.size()) == expected_) end_polyline();
  }
  void endSequence() override {
    if (in_polyline_) end_polyline();
  }

 private:
  bool mine() {
    const std::string l = getAttributes().getLayer();
    layers_seen.insert(l);
    return l == layer_;
  }
  void end_polyline() {
    in_polyline_ = false;
    Piece p{{}, closed_};
    const std::size_t n = vertices_.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 a = vertices_[k].first;
      p.points.push_back(a);
      const bool last = k + 1 == n;
      if (last && !closed_) break;
      const Vec2 b = vertices_[(k + 1) % n].first;
      const double bulge = vertices_[k].second;
      if (bulge == 0.0 || (a.x == b.x && a.y == b.y)) continue;
      // A bulge is tan(theta / 4) of the arc from a to b (counter-clockwise when positive).
      const double theta = 4.0 * std::atan(bulge), chord = norm(b - a);
      const double r = std::fabs(chord / (2.0 * std::sin(0.5 * theta)));
      const Vec2 m = 0.5 * (a + b), left = (1.0 / chord) * Vec2{-(b - a).y, (b - a).x};
      const Vec2 c = m + (0.5 * chord / std::tan(0.5 * theta)) * left;
      const Vec2 ra = a - c;
      std::vector<Vec2> arc = flatten_arc(c, r, std::atan2(ra.y, ra.x), theta, tol_);
      for (std::size_t i = 1; i + 1 < arc.size(); ++i) p.points.push_back(arc[i]);
    }
    pieces.push_back(p);
    vertices_.clear();
  }
  std::string layer_;
  double tol_;
  bool in_polyline_ = false, closed_ = false;
  int expected_ = 0;
  std::vector<std::pair<Vec2, double>> vertices_;
};

bool same(Vec2 a, Vec2 b, double eps) { return std::fabs(a.x - b.x) <= eps && std::fabs(a.y - b.y) <= eps; }

// Open pieces joined end to end (either way round) into chains; a chain that returns to its start
// is closed.
std::vector<Piece> chain(std::vector<Piece> open, double eps) {
  std::vector<Piece> out;
  while (!open.empty()) {
    Piece cur = open.back();
    open.pop_back();
    for (bool grew = true; grew;) {
      grew = false;
      for (std::size_t k = 0; k < open.size(); ++k) {
        std::vector<Vec2> q = open[k].points;
        if (same(cur.points.back(), q.back(), eps) || same(cur.points.front(), q.front(), eps)) std::reverse(q.begin(), q.end());
        if (same(cur.points.back(), q.front(), eps)) cur.points.insert(cur.points.end(), q.begin() + 1, q.end());
        else if (same(cur.points.front(), q.back(), eps)) cur.points.insert(cur.points.begin(), q.begin(), q.end() - 1);
        else continue;
        open.erase(open.begin() + static_cast<long>(k));
        grew = true;
        break;
      }
    }
    if (cur.points.size() > 3 && same(cur.points.front(), cur.points.back(), eps)) {
      cur.points.pop_back();
      cur.closed = true;
    }
    out.push_back(cur);
  }
  return out;
}

}  // namespace

DxfWalls read_walls_dxf(const std::string& path, const std::string& layer, double chord_tol) {
  if (!(chord_tol > 0.0 && std::isfinite(chord_tol)))
    throw InputError({"--chord-tol: expected a length > 0, got " + std::to_string(chord_tol)});
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError({path + ": cannot open file"});
  WallReader r(layer, chord_tol);
  DL_Dxf dxf;
  if (!dxf.in(path, &r)) throw InputError({path + ": cannot read it as a DXF file"});
  if (r.entities == 0) {
    std::string seen;
    for (const std::string& l : r.layers_seen) seen += (seen.empty() ? "" : ", ") + l;
    throw InputError({path + ": --layer: no LWPOLYLINE, LINE or ARC on layer \"" + layer + "\"; expected one of the layers with entities: " +
                      (seen.empty() ? "(none)" : seen)});
  }
  DxfWalls out;
  out.entities = r.entities;
  switch (r.insunits) {
    case 0: break;
    case 1: out.length_unit = "in"; break;
    case 4: out.length_unit = "mm"; break;
    case 5: out.length_unit = "cm"; break;
    case 6: out.length_unit = "m"; break;
    default:
      throw InputError({path + ": $INSUNITS: expected 0 (none), 1 (in), 4 (mm), 5 (cm) or 6 (m), got " + std::to_string(r.insunits)});
  }
  std::vector<Piece> closed, open;
  double extent = 0.0;
  for (const Piece& p : r.pieces)
    for (const Vec2& v : p.points) extent = std::max({extent, std::fabs(v.x), std::fabs(v.y)});
  for (Piece& p : r.pieces) (p.closed ? closed : open).push_back(p);
  for (Piece& p : chain(open, 1e-9 * std::max(extent, 1.0))) closed.push_back(p);
  std::size_t total = 0;
  for (Piece& p : closed) {
    std::vector<Vec2> pts;
    for (const Vec2& v : p.points) {
      if (!(std::fabs(v.x) <= kMaxCoordinate && std::fabs(v.y) <= kMaxCoordinate))
        throw InputError({path + ": a point beyond +-1e9 on layer \"" + layer + "\" (vjsynth's limit)"});
      if (pts.empty() || v.x != pts.back().x || v.y != pts.back().y) pts.push_back(v);
    }
    if (p.closed && pts.size() > 1 && pts.front().x == pts.back().x && pts.front().y == pts.back().y) pts.pop_back();
    if (pts.size() < (p.closed ? 3u : 2u)) continue;
    total += pts.size();
    out.walls.push_back(merge_collinear(Wall{pts, p.closed}));
  }
  if (total > kMaxWallPoints)
    throw InputError({path + ": " + std::to_string(total) + " wall points after flattening arcs; expected at most " +
                      std::to_string(kMaxWallPoints) + " (a larger --chord-tol makes fewer)"});
  if (out.walls.empty()) throw InputError({path + ": no wall with at least two distinct points on layer \"" + layer + "\""});
  return out;
}

}  // namespace vj
