#include "cad/dxf_read.hpp"

#include "geometry/wall_piece.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "cad/curve_arcs.hpp"
#include "cad/curve_flatten.hpp"
#include "cad/dxf_pairs.hpp"
#include "cad/drawn_loops.hpp"
#include "cad/dxf_text.hpp"
#include "cad/dxf_unread.hpp"
#include "cad/piece_chain.hpp"
#include "synth/io/bounded_read.hpp"

#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>

#include "geometry/angles.hpp"
#include "geometry/collinear.hpp"
#include "synth/io/geometry_file.hpp"
#include "synth/io/input_error.hpp"
#include "synth/io/length_units.hpp"
#include "geometry/distance.hpp"
#include "geometry/interval.hpp"

namespace vj {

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
  // +1 when the map is a rotation and one scale (circles stay circles, arcs keep their turn), -1
  // when it also mirrors (arcs turn the other way), 0 otherwise (a circle becomes an ellipse).
  friend int similarity_sign(const Affine& a) {
    const double s = 1e-12 * a.stretch();
    if (std::fabs(a.m00 - a.m11) <= s && std::fabs(a.m01 + a.m10) <= s) return 1;
    if (std::fabs(a.m00 + a.m11) <= s && std::fabs(a.m01 - a.m10) <= s) return -1;
    return 0;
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
  enum Kind { kLine, kArc, kPoly, kInsert, kEllipse, kSpline } kind = kLine;
  std::string layer;
  Vec2 a, b;                     // a line's ends; an arc's centre is a
  double r = 0, a0 = 0, sweep = 0;  // an arc [rad]
  std::vector<std::pair<Vec2, double>> vertices;  // a polyline's, with bulges
  bool closed = false;               // a polyline's; an arc that is a whole CIRCLE
  InsertRef insert;
  EllipseArc ellipse;
  Spline spline;
};

struct Block {
  Vec2 base;
  std::vector<BlockEntity> entities;
};

constexpr int kMaxBlockDepth = 16;

class WallReader : public DL_CreationAdapter {
 public:
  WallReader(std::string layer, double tol, std::string path, bool arcs)
      : layer_(std::move(layer)), tol_(tol), path_(std::move(path)), arcs_(arcs) {}
  std::vector<Piece> pieces;
  std::set<std::string> layers_seen;
  int insunits = 0, entities = 0;

  void setVariableInt(const std::string& key, int value, int) override {
    if (key == "$INSUNITS") insunits = value;
  }
  // A block's definition is not what is drawn: it is kept, and drawn where an INSERT places it.
  void addBlock(const DL_BlockData& d) override {
    end_open_entities();
    in_block_ = true;
    block_ = d.name;
    blocks_[block_].base = Vec2{d.bpx, d.bpy};
  }
  void addInsert(const DL_InsertData& d) override {
    end_open_entities();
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
    end_open_entities();
    in_block_ = false;
  }
  // The entities of the block being defined.
  std::vector<BlockEntity>& block_entities() { return blocks_[block_].entities; }
  void addLine(const DL_LineData& d) override {
    end_open_entities();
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
    end_open_entities();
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
    BlockEntity e;
    e.kind = BlockEntity::kArc, e.layer = getAttributes().getLayer(), e.a = {cx, d.cy}, e.r = d.radius;
    e.a0 = a1 * kDegToRad, e.sweep = sweep * kDegToRad;
    take(std::move(e));
  }
  // A CIRCLE is a closed loop, a plate like any other (a round post; a mounting hole inside a
  // plate is found later and named). Its centre is in its OCS, as an ARC's.
  void addCircle(const DL_CircleData& d) override {
    end_open_entities();
    if (!in_block_ && !mine()) return;
    if (!(d.radius > 0.0)) {
      warnings.push_back(path_ + ": a CIRCLE of radius " + shown(d.radius) + " at (" + shown(d.cx) + ", " + shown(d.cy) + ") on layer \"" +
                         getAttributes().getLayer() + "\" not read: it draws no wall");
      return;
    }
    if (!(d.radius <= kMaxCoordinate))
      throw InputError({path_ + ": a CIRCLE on layer \"" + layer_ + "\" of radius " + shown(d.radius) + "; expected at most 1e9"});
    ++entities;
    BlockEntity e;
    e.kind = BlockEntity::kArc, e.layer = getAttributes().getLayer(), e.a = {mirrored("CIRCLE") ? -d.cx : d.cx, d.cy}, e.r = d.radius;
    e.a0 = 0.0, e.sweep = 2.0 * kPi, e.closed = true;
    take(std::move(e));
  }
  // An ELLIPSE is drawn in world coordinates: centre, major axis (from the centre), the minor
  // axis's ratio to it, and the arc's parameters [rad]. Its extrusion only says which way the
  // minor axis turns from the major: (0, 0, -1) draws it mirrored.
  void addEllipse(const DL_EllipseData& d) override {
    end_open_entities();
    if (!in_block_ && !mine()) return;
    const Vec2 major{d.mx, d.my};
    const std::string where = "an ELLIPSE at (" + shown(d.cx) + ", " + shown(d.cy) + ") on layer \"" + getAttributes().getLayer() + "\"";
    if (!(norm(major) > 0.0 && norm(major) <= kMaxCoordinate))
      throw InputError({path_ + ": " + where + " with a major axis of length " + shown(norm(major)) + "; expected > 0 and at most 1e9"});
    // The format says ratio <= 1; some programs write a little more (the corpus's R13 file: 1.00953),
    // which still draws one ellipse: read as drawn, its minor axis the longer one.
    if (!(d.ratio > 0.0 && d.ratio * norm(major) <= kMaxCoordinate))
      throw InputError({path_ + ": " + where + " with axis ratio " + shown(d.ratio) + "; expected a ratio > 0 (at most 1 by the format) "
                        "whose minor axis is at most 1e9"});
    if (!(std::fabs(d.angle1) <= kMaxArcAngleDeg && std::fabs(d.angle2) <= kMaxArcAngleDeg))
      throw InputError({path_ + ": " + where + " from parameter " + shown(d.angle1) + " to " + shown(d.angle2) +
                        "; expected parameters within +-1e6 rad"});
    ++entities;
    BlockEntity e;
    e.kind = BlockEntity::kEllipse, e.layer = getAttributes().getLayer();
    const double turn = mirrored("ELLIPSE") ? -1.0 : 1.0;
    // A whole ellipse: parameters equal, or a whole number of turns apart (to 1e-9 rad, as a file
    // that writes 2 pi to 12 digits gives).
    const double span = d.angle2 - d.angle1, turns = std::round(span / (2.0 * kPi));
    const bool whole = std::fabs(span - turns * 2.0 * kPi) <= 1e-9 && (turns != 0.0 || span == 0.0);
    double sweep = whole ? 2.0 * kPi : std::fmod(span, 2.0 * kPi);
    if (sweep <= 0.0) sweep += 2.0 * kPi;
    e.ellipse = EllipseArc{{d.cx, d.cy}, major, (d.ratio * turn) * perp(major), whole ? 0.0 : d.angle1, sweep};
    e.closed = whole;
    take(std::move(e));
  }
  // A SPLINE by its control points, knots and weights (dxflib reports them after the SPLINE); one
  // given by fit points only is named, not read: the curve between fit points is the drawing
  // program's own construction.
  void addSpline(const DL_SplineData& d) override {
    end_open_entities();
    in_spline_ = in_block_ || mine();
    if (!in_spline_) return;
    spline_ = BlockEntity{};
    spline_.kind = BlockEntity::kSpline, spline_.layer = getAttributes().getLayer();
    spline_.spline.degree = static_cast<int>(d.degree);
    spline_fit_ = 0;
  }
  void addKnot(const DL_KnotData& k) override {
    if (in_spline_) spline_.spline.knots.push_back(k.k);
  }
  void addControlPoint(const DL_ControlPointData& c) override {
    if (!in_spline_) return;
    add_read_budget(1);
    spline_.spline.control.push_back({c.x, c.y});
    spline_.spline.weights.push_back(c.w);
  }
  void addFitPoint(const DL_FitPointData&) override {
    if (in_spline_) ++spline_fit_;
  }
  void end_open_entities() {
    end_open_polyline();
    if (!in_spline_) return;
    in_spline_ = false;
    const std::string where = "a SPLINE of degree " + std::to_string(spline_.spline.degree) + " on layer \"" + spline_.layer + "\"";
    if (spline_.spline.control.empty()) {
      warnings.push_back(path_ + ": " + where + " given by " + std::to_string(spline_fit_) +
                         " fit points and no control points not read: between its fit points the curve is the drawing program's "
                         "own construction (re-save it with control points)");
      return;
    }
    const std::string problem = spline_problem(spline_.spline);
    if (!problem.empty()) throw InputError({path_ + ": " + where + ": " + problem});
    ++entities;
    take(std::move(spline_));
  }
  // A curve or line read: kept as drawn inside a block, flattened now in model space.
  void take(BlockEntity e) {
    if (in_block_) {
      block_entities().push_back(std::move(e));
      return;
    }
    pieces.push_back(flatten_entity(e, tol_, 1.0, arcs_ ? 1 : 0));
  }
  double deviation() const { return deviation_; }
  // An LWPOLYLINE announces its vertex count (checked against what it gives by scan_dxf_pairs);
  // an R12 POLYLINE announces none: its VERTEX entities run to the SEQEND.
  void addPolyline(const DL_PolylineData& d) override {
    end_open_entities();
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
    add_read_budget(1);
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
  // What the file gives before it is flattened (a polyline's vertices, a spline's control points)
  // counts against the same limit as it is read, on its own: the walls' count comes when it is
  // flattened (each INSERTed copy of it again), not twice.
  void add_read_budget(long n) {
    read_points_ += n;
    if (read_points_ > static_cast<long>(kMaxWallPoints))
      throw InputError({path_ + ": more than " + std::to_string(kMaxWallPoints) + " polyline vertices and spline control points on layer \"" +
                        layer_ + "\" (and in blocks); expected at most that"});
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
        drawn_blocks_.insert({ref.name, ref.layer});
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
          // Arcs stay arcs under a placement that keeps circles circles (rotation, mirror, one scale).
          const int kept = arcs_ ? similarity_sign(t) : 0;
          Piece p = flatten_entity(e, tol, t.stretch(), kept);
          for (Vec2& v : p.points) v = t.apply(v);
          if (kept < 0)
            for (double& b : p.bulges) b = -b;  // a mirror turns each arc the other way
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
    BlockEntity e;
    e.kind = BlockEntity::kPoly, e.layer = poly_layer_, e.vertices = std::move(vertices_), e.closed = closed_;
    take(std::move(e));
    vertices_.clear();
  }
  // The entity's points within tol of it (in its own coordinates), every point counted against
  // the budget first; `stretch` bounds how much its placement stretches a length, so the distance
  // it is placed within is at most stretch times the one reached here.
  // kept_arcs != 0: arcs and bulges kept as arcs (at most a half circle each: a longer one is cut
  // into equal parts), read exactly; 0: flattened.
  Piece flatten_entity(const BlockEntity& e, double tol, double stretch, int kept_arcs = 0) {
    Piece p;
    switch (e.kind) {
      case BlockEntity::kLine:
        p.points = {e.a, e.b};
        break;
      case BlockEntity::kArc: {
        if (kept_arcs) {
          const int parts = std::max(1, static_cast<int>(std::ceil(std::fabs(e.sweep) / kPi - 1e-12)));
          add_points_budget(parts + 1);
          const double step = e.sweep / parts;
          for (int k = 0; k <= parts; ++k) p.points.push_back(e.a + e.r * Vec2{std::cos(e.a0 + k * step), std::sin(e.a0 + k * step)});
          p.bulges.assign(static_cast<std::size_t>(parts), std::tan(step / 4.0));
          break;
        }
        const long n = arc_chord_count(e.r, e.sweep, tol);
        add_points_budget(n);
        p.points = flatten_arc(e.a, e.r, e.a0, e.sweep, tol);
        note_deviation(stretch * arc_chord_deviation(e.r, e.sweep, n));
        break;
      }
      case BlockEntity::kEllipse: {
        if (kept_arcs) {  // as arcs within tol (cad/curve_arcs.hpp)
          take_arcs("an ELLIPSE", tol, stretch, p, [&](long max) { return ellipse_as_arcs(e.ellipse, tol, max); });
          break;
        }
        const long n = ellipse_chord_count(e.ellipse, tol);
        add_points_budget(n);
        p.points = flatten_ellipse(e.ellipse, tol);
        note_deviation(stretch * ellipse_chord_deviation(e.ellipse, n));
        break;
      }
      case BlockEntity::kSpline: {
        if (kept_arcs) {
          take_arcs("a SPLINE", tol, stretch, p, [&](long max) { return spline_as_arcs(e.spline, tol, max); });
          break;
        }
        FlatCurve f;
        try {
          f = flatten_spline(e.spline, tol, static_cast<long>(kMaxWallPoints) - points_ + 1);
        } catch (const std::length_error&) {
          throw InputError({path_ + ": a SPLINE on layer \"" + layer_ + "\" needs more than " + std::to_string(kMaxWallPoints) +
                            " wall points within --chord-tol " + shown(tol) + "; expected at most that (a larger --chord-tol makes fewer)"});
        }
        add_points_budget(static_cast<long>(f.points.size()));
        note_deviation(stretch * f.deviation);
        p.points = std::move(f.points);
        break;
      }
      case BlockEntity::kPoly:
        add_points_budget(static_cast<long>(e.vertices.size()));
        p = kept_arcs ? polyline_with_arcs(e.vertices, e.closed) : flatten_polyline(e.vertices, e.closed, tol, stretch);
        break;
      case BlockEntity::kInsert:
        break;
    }
    if (e.closed && e.kind != BlockEntity::kPoly && p.points.size() > 1) {  // a whole circle or ellipse
      p.points.pop_back();
      p.closed = true;
    }
    return p;
  }
  void note_deviation(double d) { deviation_ = std::max(deviation_, d); }
  // A curve made arcs by `make` (given the points left in the budget): its points counted, its
  // certified distance noted, its pieces the entity's; past the budget, an error naming it.
  template <class Make>
  void take_arcs(const char* entity, double tol, double stretch, Piece& p, Make&& make) {
    ArcCurve a;
    try {
      a = make(static_cast<long>(kMaxWallPoints) - points_ + 1);
    } catch (const std::length_error&) {
      throw InputError({path_ + ": " + entity + " on layer \"" + layer_ + "\" needs more than " + std::to_string(kMaxWallPoints) +
                        " wall points within --chord-tol " + shown(tol) + "; expected at most that (a larger --chord-tol makes fewer)"});
    }
    add_points_budget(static_cast<long>(a.points.size()));
    note_deviation(stretch * a.deviation);
    p.points = std::move(a.points);
    p.bulges = std::move(a.bulges);
    if (std::all_of(p.bulges.begin(), p.bulges.end(), [](double b) { return b == 0.0; })) p.bulges.clear();
  }
  // A polyline with its bulges as arcs; one above a half circle (|bulge| > 1) cut at its middle.
  Piece polyline_with_arcs(const std::vector<std::pair<Vec2, double>>& vertices, bool closed) {
    Piece p{{}, closed, {}};
    const std::size_t n = vertices.size();
    bool any = false;
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 a = vertices[k].first;
      p.points.push_back(a);
      if (k + 1 == n && !closed) break;
      const Vec2 b = vertices[(k + 1) % n].first;
      const double bulge = (a.x == b.x && a.y == b.y) ? 0.0 : vertices[k].second;
      any = any || bulge != 0.0;
      if (std::fabs(bulge) <= kMaxBulge) {
        p.bulges.push_back(bulge);
        continue;
      }
      const Arc arc = piece_arc(WallPiece{a, b, bulge});
      if (!(arc.radius <= kMaxCoordinate))
        throw InputError({path_ + ": a polyline bulge on layer \"" + layer_ + "\" makes an arc of radius " + std::to_string(arc.radius) +
                          "; expected at most 1e9"});
      add_points_budget(1);
      p.points.push_back(arc.point_at(arc.start + 0.5 * arc.sweep));  // the middle; each half within a half circle
      const double half = std::tan(std::atan(bulge) / 2.0);
      p.bulges.push_back(half);
      p.bulges.push_back(half);
    }
    if (!closed && !p.bulges.empty() && p.bulges.size() == p.points.size()) p.bulges.pop_back();
    if (!any) p.bulges.clear();
    return p;
  }
  Piece flatten_polyline(const std::vector<std::pair<Vec2, double>>& vertices, bool closed, double tol, double stretch) {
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
      const long chords = arc_chord_count(r, theta, tol);
      add_points_budget(chords);
      note_deviation(stretch * arc_chord_deviation(r, theta, chords));
      std::vector<Vec2> arc = flatten_arc(c, r, std::atan2(ra.y, ra.x), theta, tol);
      for (std::size_t i = 1; i + 1 < arc.size(); ++i) p.points.push_back(arc[i]);
    }
    return p;
  }
  std::string layer_;
  double tol_;
  std::string path_;
  bool arcs_ = false;  // arcs kept as arcs (DxfReadOptions::arcs)
  long points_ = 0;
  long read_points_ = 0;
  bool in_polyline_ = false, closed_ = false, in_block_ = false, polyline_mirrored_ = false;
  std::string block_, poly_layer_;
  std::map<std::string, Block> blocks_;
  std::vector<InsertRef> model_inserts_;
  long expanded_ = 0;
  int expected_ = 0;
  double deviation_ = 0.0;  // the largest certified distance of a flattened curve from its chords
  bool in_spline_ = false;
  BlockEntity spline_;
  int spline_fit_ = 0;

 public:
  std::set<std::pair<std::string, std::string>> drawn_blocks_;  // (block, the INSERT's layer) drawn

 private:
  std::vector<std::pair<Vec2, double>> vertices_;
};


// $INSUNITS as the file's header gives it (0 when absent), before dxflib reads anything, so the
// tolerances can be put in the drawing's unit first.
int header_insunits(const std::vector<DxfPair>& pairs) {
  const std::string* v = dxf_header_value(pairs, "$INSUNITS", 70);
  return v ? std::atoi(v->c_str()) : 0;
}

std::string unit_of_insunits(int code, const std::string& path) {
  switch (code) {
    case 0: return "";
    case 1: return "in";
    case 4: return "mm";
    case 5: return "cm";
    case 6: return "m";
    default:
      throw InputError({path + ": $INSUNITS: expected 0 (none), 1 (in), 4 (mm), 5 (cm) or 6 (m), got " + std::to_string(code)});
  }
}

}  // namespace

DxfWalls read_walls_dxf(const std::string& path, const std::string& layer, double chord_tol) {
  DxfReadOptions o;
  o.layer = layer;
  o.chord_tol = chord_tol;
  return read_walls_dxf(path, o);
}

DxfWalls read_walls_dxf(const std::string& path, const DxfReadOptions& opt) {
  if (!(opt.chord_tol > 0.0 && opt.chord_tol <= kMaxCoordinate))
    throw InputError({"--chord-tol: expected a length > 0 and at most 1e9, got " + shown(opt.chord_tol)});
  if (opt.join_tol && !(*opt.join_tol >= 0.0 && *opt.join_tol <= kMaxCoordinate))
    throw InputError({"--join-tol: expected a length >= 0 and at most 1e9, got " + shown(*opt.join_tol)});
  const std::string& layer = opt.layer;
  // Read within its size limit, every group checked, then handed to dxflib (cad/dxf_pairs.hpp).
  std::vector<DxfPair> pairs = scan_dxf_pairs(read_input_file(path, kMaxDxfFileBytes), path);
  decode_dxf_text(pairs, path);  // names as UTF-8, in the drawing's own code page (cad/dxf_text.hpp)
  DxfWalls out;
  out.length_unit = unit_of_insunits(header_insunits(pairs), path);
  // The tolerances, given in opt.unit, in the drawing's unit.
  const double k = !opt.unit.empty() && !out.length_unit.empty() ? mm_per_unit(opt.unit) / mm_per_unit(out.length_unit) : 1.0;
  const double chord_tol = opt.chord_tol * k;
  out.chord_tol = chord_tol;
  std::stringstream checked(dxf_pairs_text(pairs));
  WallReader r(layer, chord_tol, path, opt.arcs);
  DL_Dxf dxf;
  if (!dxf.in(checked, &r)) throw InputError({path + ": cannot read it as a DXF file"});
  r.end_open_entities();
  r.expand_inserts();
  if (r.entities == 0) {
    std::string seen;
    for (const std::string& l : r.layers_seen) seen += (seen.empty() ? "" : ", ") + l;
    throw InputError({path + ": --layer: no LINE, ARC, CIRCLE, ELLIPSE, SPLINE or polyline on layer \"" + layer +
                      "\"; expected one of the layers with entities: " + (seen.empty() ? "(none)" : seen)});
  }
  out.entities = r.entities;
  out.warnings = unread_entities(pairs, layer, path, r.drawn_blocks_);
  out.warnings.insert(out.warnings.end(), r.warnings.begin(), r.warnings.end());
  std::vector<Piece> closed, open;
  double extent = 0.0;
  for (const Piece& p : r.pieces)
    for (const Vec2& v : p.points) extent = std::max({extent, std::fabs(v.x), std::fabs(v.y)});
  for (Piece& p : r.pieces) (p.closed ? closed : open).push_back(p);
  const double join = opt.join_tol ? *opt.join_tol * k : 1e-9 * std::max(extent, 1.0);
  out.join_tol = join;
  for (Piece& p : chain(open, join, &out.largest_gap)) {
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
  out.deviation = std::max(r.deviation(), out.largest_gap);
  std::size_t total = 0;
  for (Piece& p : closed) {
    for (const Vec2& v : p.points)
      if (!(std::fabs(v.x) <= kMaxCoordinate && std::fabs(v.y) <= kMaxCoordinate))
        throw InputError({path + ": a point beyond +-1e9 on layer \"" + layer + "\" (vjsynth's limit)"});
    const std::optional<Wall> w = wall_of_chain(p);  // cad/drawn_loops.hpp
    if (!w) continue;
    total += w->points.size();
    out.walls.push_back(merge_collinear(*w));
  }
  if (total > kMaxWallPoints)
    throw InputError({path + ": " + std::to_string(total) + " wall points after flattening arcs; expected at most " +
                      std::to_string(kMaxWallPoints) + " (a larger --chord-tol makes fewer)"});
  if (out.walls.empty()) throw InputError({path + ": no wall with at least two distinct points on layer \"" + layer + "\""});
  // Loops inside plates (mounting holes, cut-outs): read as solid, which changes nothing for a
  // contact outside the plate; one a contact sits in is refused by eval (the plate's hole is not
  // modelled).
  out.inner_loops = loops_inside_loops(out.walls);
  if (!out.inner_loops.empty()) {
    char b[300];
    std::snprintf(b, sizeof b, "%s: %zu closed loop%s on layer \"%s\" lie%s inside another (a hole or cut-out in a plate, first at (%.6g, %.6g)): "
                  "read as solid, which changes nothing for contacts outside the plate",
                  path.c_str(), out.inner_loops.size(), out.inner_loops.size() > 1 ? "s" : "", layer.c_str(), out.inner_loops.size() > 1 ? "" : "s",
                  out.walls[out.inner_loops[0].first].points[0].x, out.walls[out.inner_loops[0].first].points[0].y);
    out.notes.push_back(b);
  }
  return out;
}

}  // namespace vj
