// Small helpers to validate JSON input and phrase problems as "path: expected ..., got ...".
#pragma once
#include "synth/io/bounded_read.hpp"  // read_input_file, which every reader of these files calls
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
  // A whole number from lo to hi ("a whole number from 2 to 10,000" otherwise).
  std::optional<int> whole(const nlohmann::json* v, const std::string& path, int lo, int hi);
  std::optional<bool> boolean(const nlohmann::json* v, const std::string& path);
  std::optional<std::string> string(const nlohmann::json* v, const std::string& path);
  // A name people read (a load case, a contact): 1 to 100 characters, none a control character.
  std::optional<std::string> name(const nlohmann::json* v, const std::string& path);
  // Every member of object `obj` (at `path`) must be one of `known`; a key starting with '_' is a
  // comment and passes. A typo is a problem ("unknown field"), never silently ignored.
  void only(const nlohmann::json& obj, const std::string& path, const std::vector<std::string>& known);
  // Throws InputError with every problem, each prefixed by `source_name`, if there are any.
  void throw_if_any(const std::string& source_name);
};

// The deepest nesting of arrays and objects an input file may have. vjsynth's own files need 4
// (a geometry's generator object is free-form, hence the margin); a hostile depth of 100,000
// would overflow the stack of any recursive walk (dump, copy), so it is refused before parsing.
constexpr int kMaxJsonDepth = 64;

// `text` parsed, when it is a JSON object nested at most kMaxJsonDepth deep; else InputError:
// "<source_name>: malformed JSON: ...", "<source_name>: <path>: expected a finite number, got
// '1e400' ..." (a number beyond a double, with the field it is in), a nesting message,
// "<source_name>: <path>: the key appears twice in its object ..." (a repeated key, whose value
// JSON leaves to the reader), or "(top level): expected <expected>, got ...".
nlohmann::json parse_json_object(const std::string& text, const std::string& source_name, const std::string& expected);


// The value as short text for a message: JSON, cut at 60 characters.
std::string describe(const nlohmann::json& v);

}  // namespace vj
