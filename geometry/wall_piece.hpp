// Closed-form queries on one wall edge that may be a circular arc (WallPiece, geometry/shapes.hpp):
// its arc, its box, distances to points, segments and arcs, and where a vertical or horizontal line
// meets it or its neighbourhood. A straight piece gives what the segment queries give; an arc is
// treated exactly (issue 26, item 3): a fillet is one piece, not hundreds of chords.
// Arcs sweep at most pi (|bulge| <= 1), so an arc's wedge of directions is convex.
#pragma once
#include <stdexcept>
#include <vector>

#include "geometry/distance.hpp"
#include "geometry/interval.hpp"
#include "geometry/shapes.hpp"

namespace vj {

constexpr double kMaxBulge = 1.0;  // a half circle

// The arc of a piece with bulge != 0: center, radius, and its angles counter-clockwise
// (a clockwise piece runs from b to a on it).
Arc piece_arc(const WallPiece& w);
// The same without its angles (start and sweep NaN): center, radius and the end directions, no
// trigonometry, for the queries that read only the wedge of directions (the crossings of a line
// and the neighbourhood on a vertical line, below), where a slice meets every arc near it.
Arc piece_arc_wedge(const WallPiece& w);

struct PieceBox {
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
};
// The smallest axis-aligned box holding the piece (inline for a segment: the certificates' hot path).
PieceBox arc_piece_box(const WallPiece& w);
inline PieceBox piece_box(const WallPiece& w) {
  if (!w.straight()) return arc_piece_box(w);
  return {w.a.x < w.b.x ? w.a.x : w.b.x, w.a.x < w.b.x ? w.b.x : w.a.x, w.a.y < w.b.y ? w.a.y : w.b.y, w.a.y < w.b.y ? w.b.y : w.a.y};
}
inline bool boxes_apart(const PieceBox& b, double x0, double x1, double y0, double y1) {
  return b.x1 < x0 || b.x0 > x1 || b.y1 < y0 || b.y0 > y1;
}

// The point of the piece nearest p, and its distance.
struct PiecePoint {
  Vec2 point;
  double distance = 0.0;
};
PiecePoint closest_on_piece(Vec2 p, const WallPiece& w);
// Exact minimum distances: a point, a segment p0p1, an arc to the piece (a segment's inline: the
// certificates' hot path on straight walls is what it was).
inline double point_piece_distance(Vec2 p, const WallPiece& w) {
  return w.straight() ? point_segment_distance(p, w.a, w.b).distance : closest_on_piece(p, w).distance;
}
inline double segment_piece_distance(Vec2 p0, Vec2 p1, const WallPiece& w) {
  return w.straight() ? segment_segment_distance(p0, p1, w.a, w.b).distance : arc_segment_distance(piece_arc(w), p0, p1);
}
double arc_arc_distance(const Arc& a, const Arc& b);
inline double arc_piece_distance(const Arc& a, const WallPiece& w) {
  return w.straight() ? arc_segment_distance(a, w.a, w.b) : arc_arc_distance(a, piece_arc(w));
}

// The Y where the vertical line X = u meets the piece's open neighbourhood of radius rho > 0,
// appended to out as closed intervals (up to four: two end disks and the annular sector's two
// parts; they may overlap). Empty when the line misses it.
void piece_on_vertical_line(const WallPiece& w, double rho, double u, std::vector<Interval>& out);
// The same with the piece's arc already made (piece_arc(w)), as a slice that also wants its crossings has it.
void piece_on_vertical_line(const WallPiece& w, const Arc& arc, double rho, double u, std::vector<Interval>& out);

// Crossings for the even-odd rule. The piece is cut where it turns back along the axis, and each
// monotone part from p to q counts when (p.x <= u) != (q.x <= u) (the Y of its crossing appended to
// ys); horizontally, when (p.y > y) != (q.y > y) (its X appended to xs). The piece's own ends are its
// vertices exactly, so each vertex counts once with its neighbours, as for a polyline.
void piece_crossings_vertical(const WallPiece& w, double u, std::vector<double>& ys);
void piece_crossings_vertical(const WallPiece& w, const Arc& arc, double u, std::vector<double>& ys);  // w not straight
void piece_crossings_horizontal(const WallPiece& w, double y, std::vector<double>& xs);

// Every Y at which X = u meets the piece itself (a point contact's barriers against a thin wall).
void piece_points_on_vertical_line(const WallPiece& w, double u, std::vector<double>& ys);

// The angles (from a.start, in [0, a.sweep]) at which arc a meets the piece.
void arc_meets_piece(const Arc& a, const WallPiece& w, std::vector<double>& offsets);

// What reads straight edges only (a contact shape other than a circle: its outline's tests and
// rooms, geometry/polygon_slice.hpp) refuses an arc rather than read it as its chord. Entry points
// refuse such a joint first (joint_supports_arcs), so this guards, it does not report.
inline void require_straight(const WallPiece& w) {
  if (!w.straight()) throw std::invalid_argument("an arc wall edge against a contact that is not a circle: not supported");
}

// A wall's edges as chords within `tol` of each arc (for what reads only straight edges: drawings,
// the CGAL slice). Straight walls are returned as they are.
Wall flattened(const Wall& w, double tol);

}  // namespace vj

namespace vj {
// Distance from the convex polygon (or point, or segment) h, as convex_hull gives it, to the
// piece: zero when they meet, the piece inside h included (then its ends are).
double hull_piece_distance(const std::vector<Vec2>& h, const WallPiece& w);
}  // namespace vj

namespace vj {
// The parameters s in [0, 1] at which segment p0 + s (p1 - p0) meets the arc of piece w (w not
// straight), appended; `tangent` marks a meeting where the segment only touches the circle.
struct SegmentMeet {
  double s = 0.0;
  bool tangent = false;
};
void segment_meets_arc(Vec2 p0, Vec2 p1, const WallPiece& w, std::vector<SegmentMeet>& out);

// The first s in [0, 1] at which p0 + s (p1 - p0) comes closer than `need` (> 0) to the arc of
// piece w, in closed form (its end disks and its annular sector, each met by the line in an
// interval of s); a negative value when it never does.
double first_within_arc(Vec2 p0, Vec2 p1, const WallPiece& w, double need);
}  // namespace vj
