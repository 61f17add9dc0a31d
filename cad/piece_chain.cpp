#include "cad/piece_chain.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <unordered_map>

namespace vj {

namespace {

bool same(Vec2 a, Vec2 b, double eps) { return std::fabs(a.x - b.x) <= eps && std::fabs(a.y - b.y) <= eps; }

// The open pieces' ends in a hash of cells of side eps, so that finding the piece that continues
// a chain looks at the 3 x 3 cells around its end only: chaining n pieces is O(n), not O(n^2).
class EndIndex {
 public:
  EndIndex(const std::vector<Piece>& pieces, double eps) : eps_(eps) {
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      cells_[cell(pieces[k].points.front())].push_back(k);
      cells_[cell(pieces[k].points.back())].push_back(k);
    }
  }
  // An unused piece with an end within eps of p, or -1.
  long find(Vec2 p, const std::vector<Piece>& pieces, const std::vector<bool>& used) const {
    const auto [cx, cy] = cell(p);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find({cx + dx, cy + dy});
        if (it == cells_.end()) continue;
        for (std::size_t k : it->second)
          if (!used[k] && (same(p, pieces[k].points.front(), eps_) || same(p, pieces[k].points.back(), eps_)))
            return static_cast<long>(k);
      }
    return -1;
  }

 private:
  using Cell = std::pair<long long, long long>;
  struct CellHash {
    std::size_t operator()(const Cell& c) const { return std::hash<long long>()(c.first * 1000003LL ^ c.second); }
  };
  Cell cell(Vec2 p) const { return {static_cast<long long>(std::floor(p.x / eps_)), static_cast<long long>(std::floor(p.y / eps_))}; }
  double eps_;
  std::unordered_map<Cell, std::vector<std::size_t>, CellHash> cells_;
};

// An open piece's bulges, one per segment (zeros when it has none).
std::vector<double> bulges_of(const Piece& p) {
  if (!p.bulges.empty()) return p.bulges;
  return std::vector<double>(p.points.size() > 1 ? p.points.size() - 1 : 0, 0.0);
}
// The piece the other way round: its segments in reverse order, each arc turning the other way.
void reverse_piece(std::vector<Vec2>& pts, std::vector<double>& bulges) {
  std::reverse(pts.begin(), pts.end());
  std::reverse(bulges.begin(), bulges.end());
  for (double& b : bulges) b = -b;
}

// Whether the chain returns to its start: three distinct points at least, or two with an arc
// between them (a disk drawn as two half circles).
bool closes(const std::vector<Vec2>& c, const std::vector<double>& bulges, double eps) {
  const bool arcs = std::any_of(bulges.begin(), bulges.end(), [](double b) { return b != 0.0; });
  return (c.size() > 3 || (c.size() == 3 && arcs)) && same(c.front(), c.back(), eps);
}

// Open pieces joined end to end (either way round) into chains; a chain that returns to its start
// is closed. Pieces with no point are dropped first.
}  // namespace

std::vector<Piece> chain(std::vector<Piece> open, double eps, double* largest_gap) {
  double gap = 0.0;
  open.erase(std::remove_if(open.begin(), open.end(), [](const Piece& p) { return p.points.empty(); }), open.end());
  const EndIndex index(open, eps);
  std::vector<bool> used(open.size(), false);
  std::vector<Piece> out;
  for (std::size_t start = 0; start < open.size(); ++start) {
    if (used[start]) continue;
    used[start] = true;
    std::vector<Vec2> cur = open[start].points;
    std::vector<double> bul = bulges_of(open[start]);
    for (const bool at_back : {true, false}) {  // grow the chain at its back, then at its front
      if (!at_back) reverse_piece(cur, bul);
      // Each pass uses a piece up, so there are at most n passes in all.
      for (long k; !closes(cur, bul, eps) && (k = index.find(cur.back(), open, used)) >= 0;) {
        used[static_cast<std::size_t>(k)] = true;
        std::vector<Vec2> q = open[static_cast<std::size_t>(k)].points;
        std::vector<double> qb = bulges_of(open[static_cast<std::size_t>(k)]);
        if (!same(cur.back(), q.front(), eps)) reverse_piece(q, qb);
        gap = std::max(gap, norm(cur.back() - q.front()));
        cur.insert(cur.end(), q.begin() + 1, q.end());
        bul.insert(bul.end(), qb.begin(), qb.end());
      }
    }
    reverse_piece(cur, bul);  // the start piece's own direction again
    Piece p{cur, false, {}};
    if (std::any_of(bul.begin(), bul.end(), [](double b) { return b != 0.0; })) p.bulges = bul;
    if (closes(p.points, bul, eps)) {
      gap = std::max(gap, norm(p.points.back() - p.points.front()));
      p.points.pop_back();
      p.closed = true;
    }
    out.push_back(p);
  }
  if (largest_gap) *largest_gap = gap;
  return out;
}

}  // namespace vj
