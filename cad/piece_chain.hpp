// Joining a drawing's pieces (LINEs, ARCs, open polylines) end to end into walls: the ends are
// hashed in cells of side eps, so finding the piece that continues a chain looks at the 3 x 3
// cells around an end only, and chaining n pieces is O(n), not O(n^2) (issue 21, item 4).
#pragma once
#include <vector>

#include "geometry/vec2.hpp"

namespace vj {

struct Piece {
  std::vector<Vec2> points;
  bool closed = false;
  // Segment k's bulge (points k to k + 1, the closing one for a closed piece; geometry/shapes.hpp:
  // WallPiece); empty: every segment straight. Chaining keeps them with their segments (reversed,
  // a bulge changes sign).
  std::vector<double> bulges;
};

// Open pieces joined end to end (either way round, ends within eps in each coordinate) into
// chains; a chain that returns to its start is closed. Pieces with no point are dropped. Where
// two ends are joined, the first is kept and the second dropped, so the chain lies within the
// gap between them of the pieces drawn; `largest_gap`, when given, receives the largest such gap
// (Euclidean), 0 when every join is exact.
std::vector<Piece> chain(std::vector<Piece> open, double eps, double* largest_gap = nullptr);

}  // namespace vj
