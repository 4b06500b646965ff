// The Python module nlcwfs (docs/usage.md, "Python"): the command's design,
// screen, propagate, simulate and reconstruct on numpy arrays, with its
// flags as keywords and its checks and messages (ValueError for bad input).
#include <pybind11/pybind11.h>

#include "python/bindings.hpp"

PYBIND11_MODULE(nlcwfs, m) {
  m.doc() = "nlcwfs: nonlinear curvature wavefront sensor reconstructor (docs/usage.md, \"Python\")";
  nlcwfs::py::bind_functions(m);
  nlcwfs::py::bind_sensor(m);
}
