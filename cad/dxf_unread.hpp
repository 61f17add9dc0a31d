// What a drawing has on the layer read that the wall reader (cad/dxf_read.cpp) does not turn into
// walls, from the file's group pairs alone, so that a drawing is never read short without a word.
#pragma once
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "cad/dxf_pairs.hpp"

namespace vj {

// One warning per entity type (and per block, for a block's entities) with its count and first
// handles: in model space on `layer`, and in every block an INSERT drew (`drawn_blocks`: (block,
// the INSERT's layer); an entity on layer 0 there is on the INSERT's layer). Paper space is not
// drawn. `path` names the file in each warning.
std::vector<std::string> unread_entities(const std::vector<DxfPair>& pairs, const std::string& layer, const std::string& path,
                                         const std::set<std::pair<std::string, std::string>>& drawn_blocks);

}  // namespace vj
