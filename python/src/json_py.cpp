#include "json_py.hpp"

#include <cmath>

#include "synth/io/input_error.hpp"
#include "synth/io/json_check.hpp"

namespace py = pybind11;

namespace vj::pymod {

pybind11::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<long long>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<unsigned long long>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& e : j) l.append(to_python(e));
      return std::move(l);
    }
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = to_python(it.value());
      return std::move(d);
    }
    default: return py::none();  // binary and discarded values never leave the library
  }
}

namespace {

nlohmann::json convert(const py::handle& o, const std::string& path, int depth, const std::string& what) {
  auto bad = [&](const std::string& expected) {
    const std::string type = py::str(py::type::handle_of(o).attr("__name__"));
    return InputError({what + ": " + (path.empty() ? "(top)" : path) + ": expected " + expected + ", got a Python " + type});
  };
  if (depth > kMaxJsonDepth) throw InputError({what + ": " + path + ": expected JSON nested at most " + std::to_string(kMaxJsonDepth) + " deep"});
  if (o.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(o)) return o.cast<bool>();
  if (py::isinstance<py::int_>(o)) {
    try {
      return o.cast<long long>();
    } catch (const py::cast_error&) {
      throw bad("an integer that fits in 64 bits");
    }
  }
  if (py::isinstance<py::float_>(o)) {
    const double v = o.cast<double>();
    if (!std::isfinite(v)) throw InputError({what + ": " + path + ": expected a finite number, got " + std::string(py::str(o))});
    return v;
  }
  if (py::isinstance<py::str>(o)) return o.cast<std::string>();
  if (py::isinstance<py::dict>(o)) {
    nlohmann::json j = nlohmann::json::object();
    for (auto [k, v] : o.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k)) throw bad("string keys");
      const std::string key = k.cast<std::string>();
      j[key] = convert(v, path.empty() ? key : path + "." + key, depth + 1, what);
    }
    return j;
  }
  if (py::isinstance<py::list>(o) || py::isinstance<py::tuple>(o) || py::hasattr(o, "tolist")) {
    // numpy arrays and scalars become lists and numbers first
    const py::object seq = py::hasattr(o, "tolist") ? o.attr("tolist")() : py::reinterpret_borrow<py::object>(o);
    if (!py::isinstance<py::list>(seq) && !py::isinstance<py::tuple>(seq)) return convert(seq, path, depth + 1, what);
    nlohmann::json j = nlohmann::json::array();
    std::size_t i = 0;
    for (const py::handle e : seq) j.push_back(convert(e, path + "[" + std::to_string(i++) + "]", depth + 1, what));
    return j;
  }
  throw bad("a JSON value (dict, list, str, number, bool or None)");
}

}  // namespace

nlohmann::json from_python(const pybind11::handle& o, const std::string& what) { return convert(o, "", 0, what); }

}  // namespace vj::pymod
