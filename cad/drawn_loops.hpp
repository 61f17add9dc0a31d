// What the chained pieces of a drawing become (cad/dxf_read.cpp): each chain a wall, and which
// closed walls lie inside others (holes and cut-outs in a plate, read as solid).
#pragma once
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "cad/piece_chain.hpp"
#include "geometry/shapes.hpp"

namespace vj {

// The chain as a wall: repeated points dropped (the segment from the kept one goes on with the
// dropped one's bulge), a closed chain's repeated first point dropped, its bulges kept only when
// one is an arc. None when too few points are left (3 for a closed wall of straight edges, 2 for
// one with an arc, 2 for an open wall). Collinear vertices are not merged here.
std::optional<Wall> wall_of_chain(const Piece& p);

// (inner, outer): each closed wall whose first point lies inside another closed wall whose box
// holds its box (boxes with arcs reaching past their ends), the first such outer wall.
std::vector<std::pair<std::size_t, std::size_t>> loops_inside_loops(const std::vector<Wall>& walls);

}  // namespace vj
