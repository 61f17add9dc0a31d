// CGAL's exact constructions for configuration-space slices (see cspace_slice.hpp). The only file
// of the project that includes CGAL's Minkowski-sum and Boolean-set headers.
#include "geometry/cspace_slice.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <variant>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/minkowski_sum_2.h>

#include "geometry/angles.hpp"

namespace vj {

namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = K::FT;
using Point = K::Point_2;
using Vector = K::Vector_2;
using Polygon = CGAL::Polygon_2<K>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<K>;
using PolygonSet = CGAL::Polygon_set_2<K>;

Point to_point(Vec2 v) { return Point(v.x, v.y); }

// The polygon reflected through the origin (a turn by pi: its orientation kept).
Polygon reflected(const Polygon& p) {
  Polygon out;
  for (const Point& v : p.vertices()) out.push_back(Point(-v.x(), -v.y()));
  return out;
}

Polygon translated(const Polygon& p, const Vector& t) {
  Polygon out;
  for (const Point& v : p.vertices()) out.push_back(v + t);
  return out;
}

PolygonWithHoles translated(const PolygonWithHoles& p, const Vector& t) {
  PolygonWithHoles out(translated(p.outer_boundary(), t));
  for (const Polygon& h : p.holes()) out.add_hole(translated(h, t));
  return out;
}

// The walls grown by the disk: each thin wall's segment becomes the convex hull of the disk at
// its two ends (a polygonal capsule); a closed wall's outline becomes its exact Minkowski sum with
// the disk, interior included. Returned as one union.
// `shape` may have holes (a rounded polygon whose rounding seals a pocket): a closed wall is then
// summed with it as it is, and a thin wall sweeps it as its two end copies and a parallelogram per
// edge of its outline and of each hole (a point of the sweep not in an end copy crossed the
// boundary on its way there, so lies in that edge's parallelogram).
PolygonSet grown_walls(const std::vector<Wall>& walls, const PolygonWithHoles& shape) {
  for (const Wall& w : walls)
    if (w.has_arcs()) throw std::invalid_argument("CSpaceSlice: walls with arcs (flatten them first: geometry/wall_piece.hpp)");
  const std::vector<Point> disk(shape.outer_boundary().vertices_begin(), shape.outer_boundary().vertices_end());
  std::vector<PolygonWithHoles> pieces;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Wall& wall = walls[w];
    if (wall.closed) {
      Polygon outline;
      for (Vec2 p : wall.points) outline.push_back(to_point(p));
      if (!outline.is_simple())
        throw std::invalid_argument("walls[" + std::to_string(w) + "]: a closed wall must be a simple polygon for the CGAL slice");
      if (outline.is_clockwise_oriented()) outline.reverse_orientation();
      // The sum may enclose holes (a C-shaped plate whose mouth the disk seals but whose pocket
      // is wider than the disk leaves one); they are kept: the sum is a polygon with holes.
      pieces.push_back(shape.has_holes() ? CGAL::minkowski_sum_2(outline, shape) : CGAL::minkowski_sum_2(outline, shape.outer_boundary()));
      continue;
    }
    const Polygon& outer = shape.outer_boundary();
    const bool convex = !shape.has_holes() && (outer.size() < 3 || outer.is_convex());
    for (std::size_t e = 0; e < wall.edge_count(); ++e) {
      const Vector a = to_point(wall.edge_start(e)) - CGAL::ORIGIN;
      const Vector b = to_point(wall.edge_end(e)) - CGAL::ORIGIN;
      if (!convex) {
        // A segment (+) a polygon that is not convex: the polygon at both ends, and each of its
        // edges swept along the segment (a parallelogram): every point of the sweep lies in one.
        PolygonSet sweep;
        sweep.join(translated(shape, a));
        sweep.join(translated(shape, b));
        std::vector<const Polygon*> boundaries{&outer};
        for (const Polygon& h : shape.holes()) boundaries.push_back(&h);
        for (const Polygon* bd : boundaries)
          for (std::size_t k = 0; k < bd->size(); ++k) {
            const Point s0 = (*bd)[k], s1 = (*bd)[(k + 1) % bd->size()];
            Polygon par;
            par.push_back(s0 + a);
            par.push_back(s1 + a);
            par.push_back(s1 + b);
            par.push_back(s0 + b);
            if (!par.is_simple() || par.area() == 0) continue;  // parallel to the segment: covered by the ends
            if (par.is_clockwise_oriented()) par.reverse_orientation();
            sweep.join(par);
          }
        sweep.polygons_with_holes(std::back_inserter(pieces));
        continue;
      }
      std::vector<Point> cloud;
      cloud.reserve(2 * disk.size());
      for (const Point& d : disk) {
        cloud.push_back(d + a);
        cloud.push_back(d + b);
      }
      std::vector<Point> hull;
      CGAL::convex_hull_2(cloud.begin(), cloud.end(), std::back_inserter(hull));
      pieces.emplace_back(Polygon(hull.begin(), hull.end()));
    }
  }
  PolygonSet set;
  if (!pieces.empty()) set.join(pieces.begin(), pieces.end());
  return set;
}


std::vector<Vec2> to_vec2(const Polygon& p) {
  std::vector<Vec2> out;
  out.reserve(p.size());
  for (const Point& v : p.vertices()) out.push_back({CGAL::to_double(v.x()), CGAL::to_double(v.y())});
  return out;
}

// Crossings of a polygon's boundary with the line X = x (half-open rule, so a vertex on the line
// counts once per edge pair and a vertical edge on it not at all).
void crossings(const Polygon& p, const FT& x, std::vector<FT>& ys) {
  for (auto e = p.edges_begin(); e != p.edges_end(); ++e) {
    const Point& s = e->source();
    const Point& t = e->target();
    if ((s.x() < x) == (t.x() < x)) continue;
    ys.push_back(s.y() + (x - s.x()) * (t.y() - s.y()) / (t.x() - s.x()));
  }
}

}  // namespace

struct CSpaceSlice::Impl {
  double psi = 0.0;
  bool clipped = false;
  std::vector<std::vector<PolygonWithHoles>> obstacles;  // per contact, disjoint pieces
  PolygonSet forbidden;                                   // the union over contacts
  std::vector<std::string> skipped;
};

CSpaceSlice::CSpaceSlice(const std::vector<Wall>& walls, const std::vector<Contact>& contacts, double psi,
                         const CSpaceSliceOptions& opt)
    : impl_(std::make_unique<Impl>()) {
  if (opt.disk_vertices < 8) throw std::invalid_argument("disk_vertices: expected at least 8, got " + std::to_string(opt.disk_vertices));
  impl_->psi = psi;
  impl_->obstacles.resize(contacts.size());
  const bool clip = std::isfinite(opt.clip_x.lo) && std::isfinite(opt.clip_x.hi) && std::isfinite(opt.clip_y.lo) &&
                    std::isfinite(opt.clip_y.hi);
  impl_->clipped = clip;
  PolygonSet box;
  if (clip) {
    const double m = opt.clip_margin;
    Polygon b;
    b.push_back(Point(opt.clip_x.lo - m, opt.clip_y.lo - m));
    b.push_back(Point(opt.clip_x.hi + m, opt.clip_y.lo - m));
    b.push_back(Point(opt.clip_x.hi + m, opt.clip_y.hi + m));
    b.push_back(Point(opt.clip_x.lo - m, opt.clip_y.hi + m));
    box = PolygonSet(b);
  }
  // The grown walls depend only on the shape's polygon: build them once per distinct polygon.
  std::vector<std::pair<std::vector<Vec2>, PolygonSet>> by_shape;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Contact& c = contacts[i];
    std::vector<Vec2> outline;
    std::vector<Polygon> sealed;  // pockets the rounding seals: holes of the shape
    const RoundedPolygon* rp = std::get_if<RoundedPolygon>(&c.shape);
    if (rp && rp->polygon.size() >= 3) {
      // A rounded polygon (convex or not): its polygon (+) the disk's inscribed or circumscribed
      // polygon, by CGAL's exact sum: inside or around the shape as the fit says.
      Polygon core;
      for (const Vec2& v : rp->polygon) core.push_back(to_point(rotate(v, psi)));
      if (core.is_clockwise_oriented()) core.reverse_orientation();
      if (rp->radius > 0.0) {
        const std::vector<Vec2> d = shape_polygon(ContactShape{Circle{rp->radius}}, 0.0, opt.disk_vertices, opt.fit);
        std::vector<Point> dp;
        for (const Vec2& v : d) dp.push_back(to_point(v));
        const PolygonWithHoles sum = CGAL::minkowski_sum_2(core, Polygon(dp.begin(), dp.end()));
        sealed.assign(sum.holes_begin(), sum.holes_end());
        core = sum.outer_boundary();
      }
      for (const Point& v : core.vertices()) outline.push_back({CGAL::to_double(v.x()), CGAL::to_double(v.y())});
    } else {
      outline = shape_polygon(c.shape, psi, opt.disk_vertices, opt.fit);
    }
    // The obstacle is the walls grown by the shape reflected through its center (W (+) -S); a
    // circle's polygon is its own reflection, so only other shapes are reflected (a circle's
    // slices stay as they were, bit for bit).
    if (circle_radius(c.shape) < 0.0) {
      for (Vec2& v : outline) v = Vec2{-v.x, -v.y};
      for (Polygon& h : sealed) h = reflected(h);
    }
    if (outline.empty()) {  // no area: a point contact has no grown obstacle here
      impl_->skipped.push_back(c.name);
      continue;
    }
    auto same = [&](const auto& e) {
      return e.first.size() == outline.size() &&
             std::equal(outline.begin(), outline.end(), e.first.begin(), [](Vec2 p, Vec2 q) { return p.x == q.x && p.y == q.y; });
    };
    auto it = sealed.empty() ? std::find_if(by_shape.begin(), by_shape.end(), same) : by_shape.end();
    if (it == by_shape.end()) {
      std::vector<Point> pts;
      for (Vec2 v : outline) pts.push_back(to_point(v));
      PolygonWithHoles shape(Polygon(pts.begin(), pts.end()));
      for (const Polygon& h : sealed) shape.add_hole(h);
      by_shape.emplace_back(sealed.empty() ? outline : std::vector<Vec2>{}, grown_walls(walls, shape));
      it = by_shape.end() - 1;
    }
    const Vec2 a = rotate(c.center, psi);
    const Vector shift(-a.x, -a.y);  // p + R(psi) a in grown walls  <=>  p in grown walls - R(psi) a
    std::vector<PolygonWithHoles> grown;
    it->second.polygons_with_holes(std::back_inserter(grown));
    std::vector<PolygonWithHoles>& mine = impl_->obstacles[i];
    for (const PolygonWithHoles& g : grown) mine.push_back(translated(g, shift));
    if (clip) {
      PolygonSet s;
      for (const PolygonWithHoles& g : mine) s.insert(g);
      s.intersection(box);
      mine.clear();
      s.polygons_with_holes(std::back_inserter(mine));
    }
    for (const PolygonWithHoles& g : mine) impl_->forbidden.join(g);
  }
}

CSpaceSlice::~CSpaceSlice() = default;
CSpaceSlice::CSpaceSlice(CSpaceSlice&&) noexcept = default;
CSpaceSlice& CSpaceSlice::operator=(CSpaceSlice&&) noexcept = default;

double CSpaceSlice::psi() const { return impl_->psi; }
std::size_t CSpaceSlice::contact_count() const { return impl_->obstacles.size(); }
const std::vector<std::string>& CSpaceSlice::skipped() const { return impl_->skipped; }

namespace {
std::vector<SlicePolygon> to_slice_polygons(const std::vector<PolygonWithHoles>& pieces) {
  std::vector<SlicePolygon> out;
  for (const PolygonWithHoles& p : pieces) {
    SlicePolygon s;
    s.outer = to_vec2(p.outer_boundary());
    for (const Polygon& h : p.holes()) s.holes.push_back(to_vec2(h));
    out.push_back(std::move(s));
  }
  return out;
}
}  // namespace

std::vector<SlicePolygon> CSpaceSlice::obstacle(std::size_t i) const { return to_slice_polygons(impl_->obstacles.at(i)); }

std::vector<SlicePolygon> CSpaceSlice::forbidden() const {
  std::vector<PolygonWithHoles> pieces;
  impl_->forbidden.polygons_with_holes(std::back_inserter(pieces));
  return to_slice_polygons(pieces);
}

std::vector<Interval> CSpaceSlice::free_y(double x) const {
  if (impl_->clipped) throw std::logic_error("CSpaceSlice::free_y: the slice was clipped for drawing");
  const FT X(x);
  // Every obstacle's section: open intervals between pairs of crossings (even-odd over the outer
  // boundary and the holes of one polygon with holes).
  std::vector<std::pair<FT, FT>> blocked;
  std::vector<FT> ys;
  for (const auto& per_contact : impl_->obstacles) {
    for (const PolygonWithHoles& p : per_contact) {
      ys.clear();
      crossings(p.outer_boundary(), X, ys);
      for (const Polygon& h : p.holes()) crossings(h, X, ys);
      std::sort(ys.begin(), ys.end());
      for (std::size_t k = 0; k + 1 < ys.size(); k += 2)
        if (ys[k] < ys[k + 1]) blocked.emplace_back(ys[k], ys[k + 1]);
    }
  }
  std::sort(blocked.begin(), blocked.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  // The free set is the complement of the union of open intervals: two blocked intervals that
  // only touch leave their common end free (a zero-play channel's single free y).
  std::vector<Interval> out;
  bool have_cur = false;
  FT cur_hi;  // upper end of the union of the blocked intervals seen so far
  for (const auto& b : blocked) {
    if (have_cur && b.first < cur_hi) {
      if (cur_hi < b.second) cur_hi = b.second;
      continue;
    }
    out.push_back({have_cur ? CGAL::to_double(cur_hi) : -kInf, CGAL::to_double(b.first)});
    cur_hi = b.second;
    have_cur = true;
  }
  const double lo = have_cur ? CGAL::to_double(cur_hi) : -kInf;
  out.push_back({lo, kInf});
  return out;
}

}  // namespace vj
