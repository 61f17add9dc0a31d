// vjsynth.InputError: what the CLI reports with exit status 2, raised with the same lines.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "synth/io/input_error.hpp"

namespace py = pybind11;

namespace vj::pymod {

void bind_errors(py::module_& m) {
  static py::exception<InputError> error(m, "InputError", PyExc_ValueError);
  error.doc() =
      "Bad input: every problem found, each naming the field (a JSON path or a keyword), the value and "
      "what was expected. `problems` lists them; str(e) joins them with newlines, as the CLI prints them "
      "after 'error: ' before it exits with status 2. Raised before any work is done.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object instance = py::reinterpret_borrow<py::object>(error.ptr())(py::str(e.what()));
      instance.attr("problems") = py::cast(e.problems());
      PyErr_SetObject(error.ptr(), instance.ptr());
    }
  });
}

}  // namespace vj::pymod
