// Small helpers to validate JSON input and phrase problems as "path: expected ..., got ...".
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "geometry/vec2.hpp"

namespace vj {

class JsonCheck {
 public:
  // Every problem found so far, in the order found.
  std::vector<std::string> problems;

  void fail(const std::string& path, const std::string& expected, const nlohmann::json* got);
  // The member `key` of object `obj` at `path`, or nullptr (and a problem when required).
  const nlohmann::json* member(const nlohmann::json& obj, const std::string& path, const char* key, bool required);
  std::optional<double> number(const nlohmann::json* v, const std::string& path);
  std::optional<Vec2> point(const nlohmann::json* v, const std::string& path);
  std::optional<bool> boolean(const nlohmann::json* v, const std::string& path);
  std::optional<std::string> string(const nlohmann::json* v, const std::string& path);
  // Throws InputError with every problem, each prefixed by `source_name`, if there are any.
  void throw_if_any(const std::string& source_name);
};

// `text` parsed, when it is a JSON object; else InputError: "<source_name>: malformed JSON: ..."
// or "(top level): expected <expected>, got ...".
nlohmann::json parse_json_object(const std::string& text, const std::string& source_name, const std::string& expected);

// The whole file as text; InputError naming the path when it cannot be opened.
std::string read_input_file(const std::string& path);

// The value as short text for a message: JSON, cut at 60 characters.
std::string describe(const nlohmann::json& v);

}  // namespace vj
