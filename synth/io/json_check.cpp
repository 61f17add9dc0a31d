#include "synth/io/json_check.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "synth/io/input_error.hpp"

namespace vj {

std::string describe(const nlohmann::json& v) {
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

void JsonCheck::fail(const std::string& path, const std::string& expected, const nlohmann::json* got) {
  problems.push_back(path + ": expected " + expected + ", got " + (got ? describe(*got) : std::string("nothing")));
}

const nlohmann::json* JsonCheck::member(const nlohmann::json& obj, const std::string& path, const char* key, bool required) {
  const std::string p = path.empty() ? key : path + "." + key;
  if (!obj.is_object()) return nullptr;
  auto it = obj.find(key);
  if (it == obj.end()) {
    if (required) problems.push_back(p + ": missing (required)");
    return nullptr;
  }
  return &*it;
}

std::optional<double> JsonCheck::number(const nlohmann::json* v, const std::string& path) {
  if (!v) return std::nullopt;
  if (!v->is_number() || !std::isfinite(v->get<double>())) {
    fail(path, "a finite number", v);
    return std::nullopt;
  }
  return v->get<double>();
}

std::optional<int> JsonCheck::whole(const nlohmann::json* v, const std::string& path, int lo, int hi) {
  const std::optional<double> n = number(v, path);
  if (!n) return std::nullopt;
  if (!(*n >= lo && *n <= hi && std::floor(*n) == *n)) {
    auto words = [](int k) {
      std::string s = std::to_string(k);
      for (int at = static_cast<int>(s.size()) - 3; at > (s[0] == '-' ? 1 : 0); at -= 3) s.insert(static_cast<std::size_t>(at), ",");
      return s;
    };
    fail(path, "a whole number from " + words(lo) + " to " + words(hi), v);
    return std::nullopt;
  }
  return static_cast<int>(*n);
}

std::optional<Vec2> JsonCheck::point(const nlohmann::json* v, const std::string& path) {
  if (!v) return std::nullopt;
  if (!v->is_array() || v->size() != 2) {
    fail(path, "2 numbers [x, y]", v);
    return std::nullopt;
  }
  auto x = number(&(*v)[0], path + "[0]"), y = number(&(*v)[1], path + "[1]");
  if (!x || !y) return std::nullopt;
  return Vec2{*x, *y};
}

std::optional<bool> JsonCheck::boolean(const nlohmann::json* v, const std::string& path) {
  if (!v) return std::nullopt;
  if (!v->is_boolean()) {
    fail(path, "true or false", v);
    return std::nullopt;
  }
  return v->get<bool>();
}

std::optional<std::string> JsonCheck::string(const nlohmann::json* v, const std::string& path) {
  if (!v) return std::nullopt;
  if (!v->is_string()) {
    fail(path, "a string", v);
    return std::nullopt;
  }
  return v->get<std::string>();
}

std::optional<std::string> JsonCheck::name(const nlohmann::json* v, const std::string& path) {
  auto s = string(v, path);
  if (!s) return s;
  const bool printable = std::none_of(s->begin(), s->end(), [](unsigned char ch) { return ch < 0x20 || ch == 0x7f; });
  if (s->empty() || s->size() > 100 || !printable) {
    fail(path, "a name of 1 to 100 characters, no control characters", v);
    return std::nullopt;
  }
  return s;
}

void JsonCheck::only(const nlohmann::json& obj, const std::string& path, const std::vector<std::string>& known) {
  if (!obj.is_object()) return;
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    const std::string& k = it.key();
    if (!k.empty() && k[0] == '_') continue;
    if (std::find(known.begin(), known.end(), k) != known.end()) continue;
    std::string list;
    for (const std::string& n : known) list += (list.empty() ? "" : ", ") + n;
    problems.push_back((path.empty() ? "" : path + ".") + k + ": unknown field; expected one of " + list +
                       " (a key starting with _ is a comment)");
  }
}

void JsonCheck::throw_if_any(const std::string& source_name) {
  if (problems.empty()) return;
  for (auto& p : problems) p = source_name + ": " + p;
  throw InputError(problems);
}

namespace {

// The deepest nesting of arrays and objects in `text` (strings skipped), stopping once it passes
// `limit`; `at` is the byte offset where it did. Iterative: a hostile depth costs no stack.
int nesting_depth(const std::string& text, int limit, std::size_t& at) {
  int depth = 0, deepest = 0;
  bool in_string = false;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char ch = text[k];
    if (in_string) {
      if (ch == '\\') ++k;
      else if (ch == '"') in_string = false;
      continue;
    }
    if (ch == '"') in_string = true;
    else if (ch == '[' || ch == '{') {
      deepest = std::max(deepest, ++depth);
      if (deepest > limit) { at = k; return deepest; }
    } else if (ch == ']' || ch == '}') --depth;
  }
  return deepest;
}

// The JSON path of the value being parsed, kept by nlohmann's parser callback, so that an error
// the parser raises (a number out of a double's range) can name its field.
struct PathTracker {
  struct Frame { bool array; std::size_t index; std::string key; std::vector<std::string> keys; };
  std::vector<Frame> frames;
  std::string duplicate;  // the path of the first key an object repeats, "" while none has
  std::string path() const {
    std::string p;
    for (const Frame& f : frames)
      if (f.array) p += "[" + std::to_string(f.index) + "]";
      else if (!f.key.empty()) p += (p.empty() ? "" : ".") + f.key;
    return p.empty() ? "(top level)" : p;
  }
  void value_done() {
    if (!frames.empty() && frames.back().array) ++frames.back().index;
  }
};

}  // namespace

nlohmann::json parse_json_object(const std::string& text, const std::string& source_name, const std::string& expected) {
  std::size_t at = 0;
  if (nesting_depth(text, kMaxJsonDepth, at) > kMaxJsonDepth)
    throw InputError({source_name + ": arrays and objects nested more than " + std::to_string(kMaxJsonDepth) +
                      " deep (at byte " + std::to_string(at) + "): expected at most " + std::to_string(kMaxJsonDepth) +
                      " levels (vjsynth's files need 4)"});
  nlohmann::json root;
  PathTracker track;
  using E = nlohmann::json::parse_event_t;
  auto cb = [&track](int, E event, nlohmann::json& parsed) {
    switch (event) {
      case E::object_start: track.frames.push_back({false, 0, "", {}}); break;
      case E::array_start: track.frames.push_back({true, 0, "", {}}); break;
      case E::key:
        if (!track.frames.empty()) {
          auto& f = track.frames.back();
          f.key = parsed.get<std::string>();
          // A key repeated in one object: JSON leaves which value counts to the reader (nlohmann
          // keeps the last), so the file does not say one thing; refused, by its path.
          if (std::find(f.keys.begin(), f.keys.end(), f.key) != f.keys.end()) {
            if (track.duplicate.empty()) track.duplicate = track.path();
          } else {
            f.keys.push_back(f.key);
          }
        }
        break;
      case E::object_end:
      case E::array_end: if (!track.frames.empty()) track.frames.pop_back(); track.value_done(); break;
      case E::value: track.value_done(); break;
    }
    return true;
  };
  try {
    root = nlohmann::json::parse(text, cb);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError({source_name + ": malformed JSON: " + e.what()});
  } catch (const nlohmann::json::out_of_range& e) {
    // The parser's one range error: a number beyond a double (1e400).
    std::string what = e.what();
    const auto q = what.find('\'');
    const std::string number = q == std::string::npos ? what : what.substr(q);
    throw InputError({source_name + ": " + track.path() + ": expected a finite number, got " + number +
                      " (beyond a double's range, about 1.8e308)"});
  } catch (const nlohmann::json::exception& e) {
    throw InputError({source_name + ": unreadable JSON: " + e.what()});
  }
  if (!track.duplicate.empty())
    throw InputError({source_name + ": " + track.duplicate + ": the key appears twice in its object; expected each key once " +
                      "(JSON leaves which one counts to the reader)"});
  if (!root.is_object()) {
    JsonCheck ck;
    ck.fail("(top level)", expected, &root);
    ck.throw_if_any(source_name);  // the file's name first, as for every other problem
  }
  return root;
}

}  // namespace vj
