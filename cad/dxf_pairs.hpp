// A DXF file read strictly as what it is made of: group pairs, a group code line and a value line
// (AutoCAD's DXF reference, "Group codes in numerical order"). Every check a reader of someone
// else's file needs before it trusts a value is made here, once, before any entity is built:
//  - the file is ASCII DXF: a binary DXF or a DWG is named as such, a NUL byte is refused;
//  - every code is an integer from -5 to 1071, every line shorter than 1,024 characters, the
//    last code has its value and the file ends with "0 / EOF" (else it is named truncated);
//  - a value whose code is a real (10-59, 110-149, 210-239, 460-469, 1010-1059) is a finite
//    decimal number, all of it; one whose code is an integer (60-99, 160-179, 270-289, 370-389, 400-409,
//    420-429, 440-459, 1060-1071) is an integer: "nan", "inf" or text is an error, never 0;
//  - entities number at most kMaxDxfEntities, and a count an entity announces (LWPOLYLINE's
//    vertices, 90; SPLINE's knots, control and fit points, 72/73/74; LEADER's vertices, 76) is
//    no larger than what it gives, so no reader allocates for what is not there.
// Errors are InputError naming the file, the line, the code and the value.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace vj {

constexpr std::size_t kMaxDxfEntities = 200000;
constexpr std::size_t kMaxDxfLine = 1023;  // characters a line; dxflib's own buffer is 1,024

struct DxfPair {
  int code = 0;
  std::string value;  // leading and trailing blanks and the line end removed
  int line = 0;       // of the code, 1-based
};

// The checked pairs of `text` (the whole file), for `path`'s messages.
std::vector<DxfPair> scan_dxf_pairs(const std::string& text, const std::string& path);

// The value of header variable `name` ("$INSUNITS", "$ACADVER", ...): the first one the file gives
// with group `code`, its type's (AutoCAD's DXF reference, "HEADER section group codes"); nullptr
// when there is none.
const std::string* dxf_header_value(const std::vector<DxfPair>& pairs, const std::string& name, int code);

// The text again, one pair a two-line group, "\n" line ends: what dxflib then reads (it takes
// the same values; its own line reader cannot see a CR or a long line).
std::string dxf_pairs_text(const std::vector<DxfPair>& pairs);

}  // namespace vj
