#include "cad/dxf_text.hpp"

#include <cctype>
#include <cstdint>
#include <cstdlib>

#include "synth/io/input_error.hpp"

namespace vj {

namespace {

void append_utf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// Whether s is well-formed UTF-8 (no overlong forms, no surrogates, at most U+10FFFF).
bool valid_utf8(const std::string& s) {
  for (std::size_t k = 0; k < s.size();) {
    const auto b = static_cast<unsigned char>(s[k]);
    int n = 0;
    std::uint32_t cp = 0;
    if (b < 0x80) { ++k; continue; }
    if ((b & 0xE0) == 0xC0) n = 1, cp = b & 0x1F;
    else if ((b & 0xF0) == 0xE0) n = 2, cp = b & 0x0F;
    else if ((b & 0xF8) == 0xF0) n = 3, cp = b & 0x07;
    else return false;
    for (int i = 1; i <= n; ++i) {
      if (k + i >= s.size()) return false;
      const auto c = static_cast<unsigned char>(s[k + i]);
      if ((c & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (c & 0x3F);
    }
    const std::uint32_t least[] = {0, 0x80, 0x800, 0x10000};
    if (cp < least[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    k += static_cast<std::size_t>(n) + 1;
  }
  return true;
}

// Windows-1252's 0x80 to 0x9F (0: not a character); 0xA0 to 0xFF are Latin-1's.
constexpr std::uint16_t kCp1252High[32] = {0x20AC, 0,      0x201A, 0x0192, 0x201E, 0x2026, 0x2020, 0x2021,
                                           0x02C6, 0x2030, 0x0160, 0x2039, 0x0152, 0,      0x017D, 0,
                                           0,      0x2018, 0x2019, 0x201C, 0x201D, 0x2022, 0x2013, 0x2014,
                                           0x02DC, 0x2122, 0x0161, 0x203A, 0x0153, 0,      0x017E, 0x0178};

bool cp1252_to_utf8(const std::string& s, std::string& out) {
  out.clear();
  for (const char ch : s) {
    const auto b = static_cast<unsigned char>(ch);
    if (b < 0x80) out += ch;
    else if (b < 0xA0) {
      if (kCp1252High[b - 0x80] == 0) return false;
      append_utf8(out, kCp1252High[b - 0x80]);
    } else {
      append_utf8(out, b);
    }
  }
  return true;
}

// AutoCAD's \U+XXXX escapes (four hex digits) decoded; anything else left as it is.
std::string unescape_names(const std::string& s) {
  std::string out;
  for (std::size_t k = 0; k < s.size();) {
    if (s.compare(k, 3, "\\U+") == 0 && k + 7 <= s.size()) {
      const std::string hex = s.substr(k + 3, 4);
      char* end = nullptr;
      const unsigned long cp = std::strtoul(hex.c_str(), &end, 16);
      if (end == hex.c_str() + 4 && hex.find_first_not_of("0123456789abcdefABCDEF") == std::string::npos &&
          cp != 0 && !(cp >= 0xD800 && cp <= 0xDFFF)) {
        append_utf8(out, static_cast<std::uint32_t>(cp));
        k += 7;
        continue;
      }
    }
    out += s[k++];
  }
  return out;
}

bool has_high_byte(const std::string& s) {
  for (const char ch : s)
    if (static_cast<unsigned char>(ch) >= 0x80) return true;
  return false;
}

}  // namespace

void decode_dxf_text(std::vector<DxfPair>& pairs, const std::string& path) {
  const std::string* v = dxf_header_value(pairs, "$ACADVER", 1);
  const std::string version = v ? *v : "";
  const bool utf8 = version.size() == 6 && version.compare(0, 2, "AC") == 0 && version >= "AC1021";
  const std::string* cp = dxf_header_value(pairs, "$DWGCODEPAGE", 3);
  std::string page = cp ? *cp : "";
  for (char& ch : page) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  const bool western = page.empty() || page == "ANSI_1252";
  std::string decoded;
  for (DxfPair& p : pairs) {
    // Names only: a text's contents, a comment or extended data on any layer are not read, and a
    // drawing is not refused for them.
    if (!(p.code == 2 || p.code == 6 || p.code == 7 || p.code == 8)) continue;
    if (has_high_byte(p.value)) {
      const std::string where = path + ": line " + std::to_string(p.line + 1) + ": group " + std::to_string(p.code);
      if (utf8) {
        if (!valid_utf8(p.value))
          throw InputError({where + ": text that is not UTF-8; expected UTF-8, as a drawing of AutoCAD 2007 or later ($ACADVER " +
                            version + ") is written"});
      } else if (western) {
        if (!cp1252_to_utf8(p.value, decoded))
          throw InputError({where + ": a byte that code page ANSI_1252 has no character for; expected text in the drawing's code page"});
        p.value = decoded;
      } else {
        throw InputError({where + ": text in code page " + page + ", which vjsynth does not decode; expected ASCII text, code page "
                          "ANSI_1252, or a drawing saved as AutoCAD 2007 DXF or later (UTF-8)"});
      }
    }
    p.value = unescape_names(p.value);
  }
}

}  // namespace vj
