// JSON values across the Python edge: nlohmann::json <-> Python objects (dict, list, str, int,
// float, bool, None). Nested at most kMaxJsonDepth deep, so a hostile (or cyclic) dict is an
// error with its path, not a stack overflow.
#pragma once
#include <string>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace vj::pymod {

pybind11::object to_python(const nlohmann::json& j);
// `what` names the argument in errors ("geometry dict"); throws InputError naming the path.
nlohmann::json from_python(const pybind11::handle& o, const std::string& what);

}  // namespace vj::pymod
