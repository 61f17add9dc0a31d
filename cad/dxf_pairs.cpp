#include "cad/dxf_pairs.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "synth/io/input_error.hpp"

namespace vj {

namespace {

bool is_real_code(int c) {
  return (c >= 10 && c <= 59) || (c >= 110 && c <= 149) || (c >= 210 && c <= 239) || (c >= 460 && c <= 469) ||
         (c >= 1010 && c <= 1059);
}

// The integer codes and their ranges: 16-bit, 32-bit, 64-bit, or a boolean.
bool integer_range(int c, long long& lo, long long& hi) {
  constexpr long long k16 = 32767, k32 = 2147483647LL, k64 = 9223372036854775807LL;
  if ((c >= 60 && c <= 79) || (c >= 170 && c <= 179) || (c >= 270 && c <= 289) || (c >= 370 && c <= 389) ||
      (c >= 400 && c <= 409) || (c >= 1060 && c <= 1070)) {
    lo = -k16 - 1, hi = k16;
  } else if ((c >= 90 && c <= 99) || (c >= 420 && c <= 429) || (c >= 440 && c <= 449) || c == 1071) {
    lo = -k32 - 1, hi = k32;
  } else if ((c >= 160 && c <= 169) || (c >= 450 && c <= 459)) {
    lo = -k64 - 1, hi = k64;
  } else if (c >= 290 && c <= 299) {
    lo = 0, hi = 1;
  } else {
    return false;
  }
  return true;
}

std::string shown(const std::string& v) {
  std::string s;
  for (unsigned char ch : v.substr(0, 40)) {
    if (ch >= 0x20 && ch < 0x7f) s += static_cast<char>(ch);
    else {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", ch);
      s += b;
    }
  }
  return "\"" + s + (v.size() > 40 ? "...\"" : "\"");
}

std::string trimmed(const std::string& text, std::size_t a, std::size_t b) {
  while (a < b && (text[a] == ' ' || text[a] == '\t')) ++a;
  while (b > a && (text[b - 1] == ' ' || text[b - 1] == '\t' || text[b - 1] == '\r')) --b;
  return text.substr(a, b - a);
}

// What one entity announced and gave, checked when it ends.
struct Counts {
  std::string type;
  int line = 0;
  long long announced[4] = {-1, -1, -1, -1};  // by the code that announces: 90 / 76, 72, 73, 74
  long long given[4] = {0, 0, 0, 0};          // code 10, 40, 10, 11 pairs
};

void check_counts(const Counts& e, const std::string& path) {
  struct Rule { const char* type; int slot; int announce; int given_code; const char* what; };
  static const Rule rules[] = {{"LWPOLYLINE", 0, 90, 10, "vertices"}, {"LEADER", 0, 76, 10, "vertices"},
                               {"SPLINE", 1, 72, 40, "knots"},        {"SPLINE", 2, 73, 10, "control points"},
                               {"SPLINE", 3, 74, 11, "fit points"}};
  for (const Rule& r : rules) {
    if (e.type != r.type || e.announced[r.slot] < 0) continue;
    if (e.announced[r.slot] > e.given[r.slot])
      throw InputError({path + ": line " + std::to_string(e.line) + ": " + e.type + " announces " +
                        std::to_string(e.announced[r.slot]) + " " + r.what + " (group " + std::to_string(r.announce) +
                        ") and gives " + std::to_string(e.given[r.slot]) + " (group " + std::to_string(r.given_code) +
                        "); expected no more announced than given"});
  }
}

}  // namespace

std::vector<DxfPair> scan_dxf_pairs(const std::string& text, const std::string& path) {
  if (text.rfind("AutoCAD Binary DXF", 0) == 0)
    throw InputError({path + ": a binary DXF; expected an ASCII DXF (save the drawing as ASCII DXF)"});
  if (text.size() >= 6 && text.compare(0, 4, "AC10") == 0 && std::isdigit(static_cast<unsigned char>(text[4])))
    throw InputError({path + ": a DWG drawing (it starts \"" + text.substr(0, 6) + "\"); expected a DXF (save the drawing as ASCII DXF)"});
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos)
    throw InputError({path + ": a NUL byte at offset " + std::to_string(nul) + "; expected an ASCII DXF, which has none"});
  std::vector<DxfPair> pairs;
  std::size_t at = 0, entities = 0;
  int line = 0;
  auto next_line = [&](std::string& out) {
    if (at >= text.size()) return false;
    const std::size_t end = std::min(text.find('\n', at), text.size());
    ++line;
    if (end - at > kMaxDxfLine)
      throw InputError({path + ": line " + std::to_string(line) + ": " + std::to_string(end - at) +
                        " characters; expected at most " + std::to_string(kMaxDxfLine) + " (no DXF group value is longer)"});
    out = trimmed(text, at, end);
    at = end + 1;
    return true;
  };
  Counts entity;
  std::string code_text, value;
  bool ended = false;
  while (!ended && next_line(code_text)) {  // each pass consumes a line: bounded by the file's size
    const int code_line = line;
    char* end = nullptr;
    errno = 0;
    const long code = std::strtol(code_text.c_str(), &end, 10);
    if (code_text.empty() || *end != '\0' || errno != 0 || code < -5 || code > 1071)
      throw InputError({path + ": line " + std::to_string(code_line) + ": group code " + shown(code_text) +
                        "; expected an integer from -5 to 1071 (is this a DXF file?)"});
    if (!next_line(value))
      throw InputError({path + ": line " + std::to_string(code_line) + ": group code " + std::to_string(code) +
                        " has no value: the file is truncated"});
    const int c = static_cast<int>(code);
    if (is_real_code(c)) {
      errno = 0;
      const double v = std::strtod(value.c_str(), &end);
      // Decimal only: strtod would also take hexadecimal ("0x10"), "nan" and "inf".
      if (value.empty() || *end != '\0' || !std::isfinite(v) || errno == ERANGE ||
          value.find_first_not_of("0123456789+-.eE") != std::string::npos)
        throw InputError({path + ": line " + std::to_string(line) + ": group " + std::to_string(c) + " value " + shown(value) +
                          "; expected a finite number"});
    } else if (long long lo = 0, hi = 0; integer_range(c, lo, hi)) {
      errno = 0;
      const long long v = std::strtoll(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || errno == ERANGE || v < lo || v > hi)
        throw InputError({path + ": line " + std::to_string(line) + ": group " + std::to_string(c) + " value " + shown(value) +
                          "; expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi)});
      if (!entity.type.empty()) {
        if ((c == 90 && entity.type == "LWPOLYLINE") || (c == 76 && entity.type == "LEADER")) entity.announced[0] = v;
        else if (entity.type == "SPLINE" && c >= 72 && c <= 74) entity.announced[c - 71] = v;
      }
    }
    if (c == 0) {
      check_counts(entity, path);
      entity = Counts{value, code_line, {-1, -1, -1, -1}, {0, 0, 0, 0}};
      if (++entities > kMaxDxfEntities)
        throw InputError({path + ": more than " + std::to_string(kMaxDxfEntities) + " entities and objects; expected at most that "
                          "(vjsynth's limit for a drawing)"});
      ended = value == "EOF";
    } else if (c == 10) {
      ++entity.given[0], ++entity.given[2];
    } else if (c == 40) {
      ++entity.given[1];
    } else if (c == 11) {
      ++entity.given[3];
    }
    pairs.push_back(DxfPair{c, value, code_line});
  }
  if (pairs.empty()) throw InputError({path + ": empty; expected a DXF drawing"});
  if (!ended) throw InputError({path + ": no \"0 / EOF\" at its end: the file is truncated (or not a whole DXF)"});
  return pairs;
}

const std::string* dxf_header_value(const std::vector<DxfPair>& pairs, const std::string& name, int code) {
  for (std::size_t k = 0; k + 1 < pairs.size(); ++k)
    if (pairs[k].code == 9 && pairs[k].value == name && pairs[k + 1].code == code) return &pairs[k + 1].value;
  return nullptr;
}

std::string dxf_pairs_text(const std::vector<DxfPair>& pairs) {
  std::string s;
  for (const DxfPair& p : pairs) {
    s += std::to_string(p.code);
    s += '\n';
    s += p.value;
    s += '\n';
  }
  return s;
}

}  // namespace vj
