// The vjsynth Python module (python/README.md): the library's evaluator, synthesis, comparison
// and sweeps, with NumPy arrays out and InputError carrying the CLI's messages.
#include "bindings.hpp"

PYBIND11_MODULE(_vjsynth, m) {
  m.doc() = "vjsynth's C++ library: exact evaluation, synthesis, comparison and sweeps of variable joints.";
  m.attr("__version__") = VJ_VERSION;
  vj::pymod::bind_errors(m);
  vj::pymod::bind_geometry(m);
  vj::pymod::bind_evaluate(m);
  vj::pymod::bind_spec(m);
  vj::pymod::bind_synthesize(m);
  vj::pymod::bind_sweep(m);
}
