#include "cad/dxf_unread.hpp"

#include <map>

namespace vj {

std::vector<std::string> unread_entities(const std::vector<DxfPair>& pairs, const std::string& layer, const std::string& path,
                                         const std::set<std::pair<std::string, std::string>>& drawn_blocks) {
  static const std::set<std::string> read = {"LINE", "ARC", "CIRCLE", "ELLIPSE", "SPLINE", "LWPOLYLINE", "POLYLINE",
                                             "VERTEX", "SEQEND", "INSERT", "ATTRIB", "BLOCK", "ENDBLK"};
  struct Unread {
    std::string type, layer, handle, block;
  };
  std::vector<Unread> found;
  std::string section, type, on = "0", handle, block;
  bool paper = false, want_section = false, want_block = false;
  auto close_entity = [&] {
    if (type.empty() || read.count(type) || paper) return;
    if (section == "ENTITIES") found.push_back({type, on, handle, ""});
    else if (section == "BLOCKS" && !block.empty()) found.push_back({type, on, handle, block});
  };
  for (const DxfPair& p : pairs) {
    if (p.code == 0) {
      close_entity();
      type = p.value == "SECTION" || p.value == "ENDSEC" || p.value == "EOF" ? "" : p.value;
      if (p.value == "SECTION") want_section = true;
      if (p.value == "ENDSEC") section.clear();
      if (p.value == "BLOCK") want_block = true, block.clear();
      if (p.value == "ENDBLK") block.clear();
      on = "0", handle.clear(), paper = false;
    } else if (p.code == 2 && want_section) {
      section = p.value, want_section = false;
    } else if (p.code == 2 && want_block) {
      block = p.value, want_block = false;
    } else if (p.code == 8) {
      on = p.value;
    } else if (p.code == 5) {
      handle = p.value;
    } else if (p.code == 67) {
      paper = p.value == "1";
    }
  }
  std::map<std::pair<std::string, std::string>, std::vector<std::string>> unread;  // (type, block or "") -> handles
  for (const Unread& u : found) {
    if (u.block.empty()) {
      if (u.layer == layer) unread[{u.type, ""}].push_back(u.handle);
      continue;
    }
    for (const auto& [name, insert_layer] : drawn_blocks)
      if (name == u.block && (u.layer == "0" ? insert_layer : u.layer) == layer) {
        unread[{u.type, u.block}].push_back(u.handle);
        break;
      }
  }
  std::vector<std::string> out;
  for (const auto& [key, handles] : unread) {
    std::string first;
    for (std::size_t k = 0; k < handles.size() && k < 5; ++k) first += (k ? ", " : "") + (handles[k].empty() ? "?" : handles[k]);
    out.push_back(path + ": " + std::to_string(handles.size()) + " " + key.first + (handles.size() > 1 ? "s" : "") +
                  (key.second.empty() ? "" : " in block \"" + key.second + "\"") + " (handle" + (handles.size() > 1 ? "s " : " ") + first +
                  (handles.size() > 5 ? ", ..." : "") + ") on layer \"" + layer +
                  "\" not read: vjsynth reads LINE, ARC, CIRCLE, ELLIPSE, SPLINE, LWPOLYLINE, R12 POLYLINE and INSERT; the walls may "
                  "be incomplete");
  }
  return out;
}

}  // namespace vj
