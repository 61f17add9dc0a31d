// A DXF's names (groups 2, 6, 7, 8: blocks, line types, text styles, layers) as UTF-8, decoded as
// the drawing says they are written (AutoCAD's DXF reference, header variables $ACADVER and
// $DWGCODEPAGE), before any is matched or shown; other text (a TEXT's contents, comments, extended
// data) is not read, and nothing in it refuses a drawing:
//  - AutoCAD 2007 and later ($ACADVER AC1021 on) write UTF-8: a value that is not valid UTF-8 is an
//    error;
//  - earlier versions write in $DWGCODEPAGE: ANSI_1252 (Western European, AutoCAD's default, and
//    what a drawing that names no code page is taken to be) is decoded; a byte above 127 in any
//    other code page is an error naming it, never shown as raw bytes or matched against a name;
//  - a name may carry AutoCAD's escape \U+XXXX for a character its code page lacks; it is decoded
//    to that character.
// Errors are InputError naming the file, the line, the group and what was expected.
#pragma once
#include <string>
#include <vector>

#include "cad/dxf_pairs.hpp"

namespace vj {

void decode_dxf_text(std::vector<DxfPair>& pairs, const std::string& path);

}  // namespace vj
