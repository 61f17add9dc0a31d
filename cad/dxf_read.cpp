#include "cad/dxf_read.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>

#include "cad/dxf_pairs.hpp"
#include "cad/piece_chain.hpp"
#include "synth/io/bounded_read.hpp"

#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>

#include "geometry/angles.hpp"
#include "geometry/collinear.hpp"
#include "synth/io/geometry_file.hpp"
#include "synth/io/input_error.hpp"

namespace vj {

long arc_chord_count(double r, double s, double chord_tol) {
  // A chord of angle phi stays within r (1 - cos(phi / 2)) of its arc.
  const double phi = chord_tol < r ? 2.0 * std::acos(1.0 - chord_tol / r) : kPi / 2;
  const double n = std::ceil(std::fabs(s) / std::min(phi, kPi / 2));
  return n >= 1e15 ? 1000000000000000L : std::max(1L, static_cast<long>(n));
}

std::vector<Vec2> flatten_arc(Vec2 c, double r, double a0, double s, double chord_tol) {
  const long n = arc_chord_count(r, s, chord_tol);
  if (n > static_cast<long>(kMaxWallPoints))
    throw InputError({"an arc of radius " + std::to_string(r) + " needs " + std::to_string(n) + " chords within " + std::to_string(chord_tol) +
                      "; expected at most " + std::to_string(kMaxWallPoints) + " wall points (a larger --chord-tol makes fewer)"});
  std::vector<Vec2> pts;
  for (long k = 0; k <= n; ++k) {
    const double a = a0 + s * k / n;
    pts.push_back(c + r * Vec2{std::cos(a), std::sin(a)});
  }
  return pts;
}

namespace {

std::string shown(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}


// A plane affine map p -> M p + t: an INSERT's placement (translation, rotation, scale, mirror).
struct Affine {
  double m00 = 1, m01 = 0, m10 = 0, m11 = 1;
  Vec2 t{0, 0};
  Vec2 apply(Vec2 p) const { return Vec2{m00 * p.x + m01 * p.y, m10 * p.x + m11 * p.y} + t; }
  Affine then(const Affine& inner) const {  // this after inner
    Affine o;
    o.m00 = m00 * inner.m00 + m01 * inner.m10, o.m01 = m00 * inner.m01 + m01 * inner.m11;
    o.m10 = m10 * inner.m00 + m11 * inner.m10, o.m11 = m10 * inner.m01 + m11 * inner.m11;
    o.t = apply(inner.t);
    return o;
  }
  // A bound on how much the map stretches a length (the Frobenius norm bounds the operator norm).
  double stretch() const { return std::sqrt(m00 * m00 + m01 * m01 + m10 * m10 + m11 * m11); }
};

// An INSERT as drawn: block name, insertion point (in its OCS), scales, rotation [deg], array.
struct InsertRef {
  std::string name, layer;
  Vec2 at;
  double sx = 1, sy = 1, angle_deg = 0;
  int cols = 1, rows = 1;
  double col_sp = 0, row_sp = 0;
  bool mirrored = false;
};

// An entity of a block definition, kept as drawn (block coordinates, its OCS applied) until an
// INSERT places it; arcs and bulges are flattened then, at the insert's scale.
struct BlockEntity {
  enum Kind { kLine, kArc, kPoly, kInsert } kind = kLine;
  std::string layer;
  Vec2 a, b;                     // a line's ends; an arc's centre is a
  double r = 0, a0 = 0, sweep = 0;  // an arc [rad]
  std::vector<std::pair<Vec2, double>> vertices;  // a polyline's, with bulges
  bool closed = false;
  InsertRef insert;
};

struct Block {
  Vec2 base;
  std::vector<BlockEntity> entities;
};

constexpr int kMaxBlockDepth = 16;

class WallReader : public DL_CreationAdapter {
 public:
  WallReader(std::string layer, double tol, std::string path) : layer_(std::move(layer)), tol_(tol), path_(std::move(path)) {}
  std::vector<Piece> pieces;
  std::set<std::string> layers_seen;
  int insunits = 0, entities = 0;

  void setVariableInt(const std::string& key, int value, int) override {
    if (key == "$INSUNITS") insunits = value;
  }
  // A block's definition is not what is drawn: it is kept, and drawn where an INSERT places it.
  void addBlock(const DL_BlockData& d) override {
    end_open_polyline();
    in_block_ = true;
    block_ = d.name;
    blocks_[block_].base = Vec2{d.bpx, d.bpy};
  }
  void addInsert(const DL_InsertData& d) override {
    end_open_polyline();
    if (!in_block_ && getAttributes().isInPaperSpace()) return;
    const bool mirror = mirrored("INSERT");
    if (!(d.cols >= 1 && d.rows >= 1 && static_cast<long>(d.cols) * d.rows <= static_cast<long>(kMaxWallPoints)))
      throw InputError({path_ + ": an INSERT of block \"" + d.name + "\" as an array of " + std::to_string(d.cols) + " x " +
                        std::to_string(d.rows) + "; expected at most " + std::to_string(kMaxWallPoints) + " copies"});
    InsertRef ref{d.name, getAttributes().getLayer(), Vec2{d.ipx, d.ipy} /* OCS: placement() mirrors */, d.sx, d.sy, d.angle,
                  d.cols, d.rows, d.colSp, d.rowSp, mirror};
    if (in_block_) {
      BlockEntity e;
      e.kind = BlockEntity::kInsert, e.layer = ref.layer, e.insert = ref;
      block_entities().push_back(e);
    } else {
      model_inserts_.push_back(ref);
    }
  }
  // Draws every model-space INSERT (after the whole file is read, so a block defined after its
  // INSERT is found too).
  void expand_inserts() {
    for (const InsertRef& ref : model_inserts_) expand(ref, Affine{}, 0);
  }
  std::vector<std::string> warnings;
  void endBlock() override {
    end_open_polyline();
    in_block_ = false;
  }
  // The entities of the block being defined.
  std::vector<BlockEntity>& block_entities() { return blocks_[block_].entities; }
  void addLine(const DL_LineData& d) override {
    end_open_polyline();
    if (in_block_) {
      BlockEntity e;
      e.kind = BlockEntity::kLine, e.layer = getAttributes().getLayer(), e.a = {d.x1, d.y1}, e.b = {d.x2, d.y2};
      block_entities().push_back(e);
      return;
    }
    if (!mine()) return;
    ++entities;
    pieces.push_back({{{d.x1, d.y1}, {d.x2, d.y2}}, false});
  }
  void addArc(const DL_ArcData& d) override {
    end_open_polyline();
    if (!in_block_ && !mine()) return;
    ++entities;
    // Angles in degrees, counter-clockwise; beyond 1e6 degrees a double cannot place the end to
    // 1e-9 of a turn, so such an angle is refused, not reduced.
    if (!(std::fabs(d.angle1) <= kMaxArcAngleDeg && std::fabs(d.angle2) <= kMaxArcAngleDeg))
      throw InputError({path_ + ": an ARC on layer \"" + layer_ + "\" from " + std::to_string(d.angle1) + " to " + std::to_string(d.angle2) +
                        " degrees; expected angles within +-1e6 degrees"});
    if (!(d.radius > 0.0 && d.radius <= kMaxCoordinate))
      throw InputError({path_ + ": an ARC on layer \"" + layer_ + "\" of radius " + std::to_string(d.radius) +
                        "; expected a radius > 0 and at most 1e9"});
    // An ARC is in its object coordinate system: with extrusion (0, 0, -1) (a MIRROR in CAD) OCS x
    // is world -x, so the centre's x and the angles mirror (a -> 180 - a) and the sweep runs the
    // other way: counter-clockwise from 180 - angle2 to 180 - angle1.
    const bool mirror = mirrored("ARC");
    const double cx = mirror ? -d.cx : d.cx, a1 = mirror ? 180.0 - d.angle2 : d.angle1, a2 = mirror ? 180.0 - d.angle1 : d.angle2;
    double sweep = std::fmod(a2 - a1, 360.0);  // in (-360, 360): no loop over a value read from the file
    if (sweep <= 0.0) sweep += 360.0;
    if (in_block_) {
      BlockEntity e;
      e.kind = BlockEntity::kArc, e.layer = getAttributes().getLayer(), e.a = {cx, d.cy}, e.r = d.radius;
      e.a0 = a1 * kDegToRad, e.sweep = sweep * kDegToRad;
      block_entities().push_back(e);
      return;
    }
    add_points_budget(arc_chord_count(d.radius, sweep * kDegToRad, tol_));
    pieces.push_back({flatten_arc({cx, d.cy}, d.radius, a1 * kDegToRad, sweep * kDegToRad, tol_), false});
  }
  // An LWPOLYLINE announces its vertex count (checked against what it gives by scan_dxf_pairs);
  // an R12 POLYLINE announces none: its VERTEX entities run to the SEQEND.
  void addPolyline(const DL_PolylineData& d) override {
    end_open_polyline();
    in_polyline_ = in_block_ || mine();
    if (!in_polyline_) return;
    poly_layer_ = getAttributes().getLayer();
    ++entities;
    vertices_.clear();
    closed_ = (d.flags & 1) != 0;
    expected_ = static_cast<int>(d.number);
    polyline_mirrored_ = mirrored("polyline");  // its vertices are in its OCS, as an ARC's centre
  }
  void addVertex(const DL_VertexData& d) override {
    if (!in_polyline_) return;
    add_points_budget(1);
    // Mirrored OCS: x is world -x, and a bulge's arc turns the other way.
    vertices_.push_back(polyline_mirrored_ ? std::pair{Vec2{-d.x, d.y}, -d.bulge} : std::pair{Vec2{d.x, d.y}, d.bulge});
    if (expected_ > 0 && static_cast<int>(vertices_.size()) == expected_) end_polyline();
  }
  void endSequence() override { end_open_polyline(); }
  void end_open_polyline() {
    if (in_polyline_) end_polyline();
  }

 private:
  // An entity drawn in model space on the layer read; block definitions and paper space are not.
  bool mine() {
    if (in_block_ || getAttributes().isInPaperSpace()) return false;
    const std::string l = getAttributes().getLayer();
    layers_seen.insert(l);
    return l == layer_;
  }
  // Whether the entity's extrusion is (0, 0, -1), the mirrored OCS; one off the z axis is not a
  // profile in the XY plane and is refused.
  bool mirrored(const char* what) {
    const DL_Extrusion* e = getExtrusion();
    if (!e) return false;
    const double* n = e->getDirection();
    if (std::fabs(n[0]) < 1e-12 && std::fabs(n[1]) < 1e-12 && n[2] != 0.0) return n[2] < 0.0;
    throw InputError({path_ + ": a " + std::string(what) + " on layer \"" + layer_ + "\" with extrusion (" + shown(n[0]) + ", " +
                      shown(n[1]) + ", " + shown(n[2]) + "); expected (0, 0, 1) or (0, 0, -1): a profile drawn in the XY plane"});
  }
  // Every point the reader makes counts against the walls' limit before it is made.
  void add_points_budget(long n) {
    points_ += n;
    if (points_ > static_cast<long>(kMaxWallPoints))
      throw InputError({path_ + ": more than " + std::to_string(kMaxWallPoints) + " wall points on layer \"" + layer_ +
                        "\" after flattening arcs at --chord-tol " + std::to_string(tol_) +
                        "; expected at most that (a larger --chord-tol makes fewer)"});
  }
  // The placement of copy (col, row) of an INSERT: translate to its point, rotate, step along the
  // array, scale, and take the block's base point to the origin; a mirrored OCS mirrors x last.
  Affine placement(const InsertRef& ref, int col, int row) const {
    const auto it = blocks_.find(ref.name);
    const Vec2 base = it == blocks_.end() ? Vec2{0, 0} : it->second.base;
    const double c = std::cos(ref.angle_deg * kDegToRad), s = std::sin(ref.angle_deg * kDegToRad);
    const Vec2 step{col * ref.col_sp, row * ref.row_sp};
    Affine a;
    a.m00 = c * ref.sx, a.m01 = -s * ref.sy, a.m10 = s * ref.sx, a.m11 = c * ref.sy;
    a.t = ref.at + Vec2{c * step.x - s * step.y, s * step.x + c * step.y} - Vec2{a.m00 * base.x + a.m01 * base.y, a.m10 * base.x + a.m11 * base.y};
    if (ref.mirrored) {
      Affine m;
      m.m00 = -1;
      a = m.then(a);
    }
    return a;
  }
  void expand(const InsertRef& ref, const Affine& outer, int depth) {
    if (depth >= kMaxBlockDepth)
      throw InputError({path_ + ": blocks nested more than " + std::to_string(kMaxBlockDepth) + " deep at block \"" + ref.name +
                        "\" (or a block that inserts itself); expected fewer"});
    if (!(std::fabs(ref.sx) <= kMaxCoordinate && std::fabs(ref.sy) <= kMaxCoordinate && std::fabs(ref.angle_deg) <= kMaxArcAngleDeg &&
          ref.sx != 0.0 && ref.sy != 0.0))
      throw InputError({path_ + ": an INSERT of block \"" + ref.name + "\" with scale (" + shown(ref.sx) + ", " + shown(ref.sy) +
                        ") and rotation " + shown(ref.angle_deg) + " degrees; expected non-zero scales within 1e9 and an angle within 1e6"});
    const auto it = blocks_.find(ref.name);
    if (it == blocks_.end()) {
      warnings.push_back(path_ + ": an INSERT of block \"" + ref.name + "\", which the file does not define: nothing drawn");
      return;
    }
    for (int row = 0; row < ref.rows; ++row)
      for (int col = 0; col < ref.cols; ++col) {
        const Affine t = outer.then(placement(ref, col, row));
        const double tol = tol_ / std::max(t.stretch(), 1e-300);  // chords within tol_ after the placement
        for (const BlockEntity& e : it->second.entities) {
          const std::string on = e.layer == "0" ? ref.layer : e.layer;  // layer 0 inside a block takes the INSERT's
          if (e.kind == BlockEntity::kInsert) {
            InsertRef child = e.insert;
            if (child.layer == "0") child.layer = ref.layer;
            expand(child, t, depth + 1);
            continue;
          }
          if (on != layer_) continue;
          Piece p;
          if (e.kind == BlockEntity::kLine) {
            p.points = {e.a, e.b};
          } else if (e.kind == BlockEntity::kArc) {
            add_points_budget(arc_chord_count(e.r, e.sweep, tol));
            p.points = flatten_arc(e.a, e.r, e.a0, e.sweep, tol);
          } else {
            add_points_budget(static_cast<long>(e.vertices.size()));
            p = flatten_polyline(e.vertices, e.closed, tol);
          }
          for (Vec2& v : p.points) v = t.apply(v);
          if (++expanded_ > static_cast<long>(kMaxDxfEntities))
            throw InputError({path_ + ": more than " + std::to_string(kMaxDxfEntities) + " pieces on layer \"" + layer_ +
                              "\" after expanding INSERTs; expected at most that"});
          ++entities;
          pieces.push_back(std::move(p));
        }
      }
  }
  void end_polyline() {
    in_polyline_ = false;
    if (in_block_) {
      block_entities().push_back({BlockEntity::kPoly, poly_layer_, {}, {}, 0, 0, 0, vertices_, closed_, {}});
    } else {
      pieces.push_back(flatten_polyline(vertices_, closed_, tol_));
    }
    vertices_.clear();
  }
  Piece flatten_polyline(const std::vector<std::pair<Vec2, double>>& vertices, bool closed, double tol) {
    Piece p{{}, closed};
    const std::size_t n = vertices.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 a = vertices[k].first;
      p.points.push_back(a);
      const bool last = k + 1 == n;
      if (last && !closed) break;
      const Vec2 b = vertices[(k + 1) % n].first;
      const double bulge = vertices[k].second;
      if (bulge == 0.0 || (a.x == b.x && a.y == b.y)) continue;
      // A bulge is tan(theta / 4) of the arc from a to b (counter-clockwise when positive).
      const double theta = 4.0 * std::atan(bulge), chord = norm(b - a);
      const double r = std::fabs(chord / (2.0 * std::sin(0.5 * theta)));
      const Vec2 m = 0.5 * (a + b), left = (1.0 / chord) * Vec2{-(b - a).y, (b - a).x};
      const Vec2 c = m + (0.5 * chord / std::tan(0.5 * theta)) * left;
      const Vec2 ra = a - c;
      if (!(r <= kMaxCoordinate))
        throw InputError({path_ + ": a polyline bulge on layer \"" + layer_ + "\" makes an arc of radius " + std::to_string(r) +
                          "; expected at most 1e9"});
      add_points_budget(arc_chord_count(r, theta, tol));
      std::vector<Vec2> arc = flatten_arc(c, r, std::atan2(ra.y, ra.x), theta, tol);
      for (std::size_t i = 1; i + 1 < arc.size(); ++i) p.points.push_back(arc[i]);
    }
    return p;
  }
  std::string layer_;
  double tol_;
  std::string path_;
  long points_ = 0;
  bool in_polyline_ = false, closed_ = false, in_block_ = false, polyline_mirrored_ = false;
  std::string block_, poly_layer_;
  std::map<std::string, Block> blocks_;
  std::vector<InsertRef> model_inserts_;
  long expanded_ = 0;
  int expected_ = 0;
  std::vector<std::pair<Vec2, double>> vertices_;
};


// What is drawn on the layer in model space that the reader does not turn into walls, by type with
// a count and the first handles, so that a drawing is never read short without a word.
std::vector<std::string> unread_entities(const std::vector<DxfPair>& pairs, const std::string& layer, const std::string& path) {
  static const std::set<std::string> read = {"LINE", "ARC", "LWPOLYLINE", "POLYLINE", "VERTEX", "SEQEND", "INSERT", "ATTRIB"};
  std::map<std::string, std::vector<std::string>> unread;  // type -> handles
  std::string section, type, on = "0", handle;
  bool paper = false, want_name = false;
  auto close_entity = [&] {
    if (section == "ENTITIES" && !type.empty() && on == layer && !paper && !read.count(type)) unread[type].push_back(handle);
  };
  for (const DxfPair& p : pairs) {
    if (p.code == 0) {
      close_entity();
      type = p.value == "SECTION" || p.value == "ENDSEC" || p.value == "EOF" ? "" : p.value;
      if (p.value == "SECTION") want_name = true;
      if (p.value == "ENDSEC") section.clear();
      on = "0", handle.clear(), paper = false;
    } else if (p.code == 2 && want_name) {
      section = p.value, want_name = false;
    } else if (p.code == 8) {
      on = p.value;
    } else if (p.code == 5) {
      handle = p.value;
    } else if (p.code == 67) {
      paper = p.value == "1";
    }
  }
  std::vector<std::string> out;
  for (const auto& [t, handles] : unread) {
    std::string first;
    for (std::size_t k = 0; k < handles.size() && k < 5; ++k) first += (k ? ", " : "") + (handles[k].empty() ? "?" : handles[k]);
    out.push_back(path + ": " + std::to_string(handles.size()) + " " + t + (handles.size() > 1 ? "s" : "") + " (handle" +
                  (handles.size() > 1 ? "s " : " ") + first + (handles.size() > 5 ? ", ..." : "") + ") on layer \"" + layer +
                  "\" not read: vjsynth reads LINE, ARC, LWPOLYLINE, R12 POLYLINE and INSERT; the walls may be incomplete");
  }
  return out;
}

}  // namespace

DxfWalls read_walls_dxf(const std::string& path, const std::string& layer, double chord_tol) {
  if (!(chord_tol > 0.0 && chord_tol <= kMaxCoordinate))
    throw InputError({"--chord-tol: expected a length > 0 and at most 1e9, got " + shown(chord_tol)});
  // Read within its size limit, every group checked, then handed to dxflib (cad/dxf_pairs.hpp).
  const std::vector<DxfPair> pairs = scan_dxf_pairs(read_input_file(path, kMaxDxfFileBytes), path);
  std::stringstream checked(dxf_pairs_text(pairs));
  WallReader r(layer, chord_tol, path);
  DL_Dxf dxf;
  if (!dxf.in(checked, &r)) throw InputError({path + ": cannot read it as a DXF file"});
  r.end_open_polyline();
  r.expand_inserts();
  if (r.entities == 0) {
    std::string seen;
    for (const std::string& l : r.layers_seen) seen += (seen.empty() ? "" : ", ") + l;
    throw InputError({path + ": --layer: no LWPOLYLINE, LINE or ARC on layer \"" + layer + "\"; expected one of the layers with entities: " +
                      (seen.empty() ? "(none)" : seen)});
  }
  DxfWalls out;
  out.entities = r.entities;
  out.warnings = unread_entities(pairs, layer, path);
  out.warnings.insert(out.warnings.end(), r.warnings.begin(), r.warnings.end());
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
  const double join = 1e-9 * std::max(extent, 1.0);
  for (Piece& p : chain(open, join)) {
    if (!p.closed && p.points.size() >= 2) {
      char b[400];
      std::snprintf(b, sizeof b,
                    "%s: an open wall of %zu points on layer \"%s\", from (%.9g, %.9g) to (%.9g, %.9g): its ends meet no other piece "
                    "within %.3g; it is read as a thin wall, not a plate",
                    path.c_str(), p.points.size(), layer.c_str(), p.points.front().x, p.points.front().y, p.points.back().x,
                    p.points.back().y, join);
      out.warnings.push_back(b);
    }
    closed.push_back(p);
  }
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
