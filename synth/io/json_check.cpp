#include "synth/io/json_check.hpp"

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

void JsonCheck::throw_if_any(const std::string& source_name) {
  if (problems.empty()) return;
  for (auto& p : problems) p = source_name + ": " + p;
  throw InputError(problems);
}

nlohmann::json parse_json_object(const std::string& text, const std::string& source_name, const std::string& expected) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError({source_name + ": malformed JSON: " + e.what()});
  }
  if (!root.is_object()) {
    JsonCheck ck;
    ck.fail("(top level)", expected, &root);
    throw InputError(ck.problems);
  }
  return root;
}

std::string read_input_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path + ": cannot open file"});
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace vj
