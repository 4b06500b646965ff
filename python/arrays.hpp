// numpy arrays and the model's Eigen arrays (model/field.hpp: row-major, so
// C order). In: any array numpy can convert to C-contiguous float64 or
// complex128 (already such an array converts without a copy), copied once
// into the model's type. Out: the model's array moved onto the heap and
// handed to numpy without a copy; a stack of planes is gathered into one
// (P, N, N) array.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <string>
#include <vector>

#include "model/field.hpp"

namespace nlcwfs::py {

using RealArray = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;
using ComplexArray = pybind11::array_t<cplx, pybind11::array::c_style | pybind11::array::forcecast>;

// `what` names the argument in messages ("phase: a 2-D array ...").
Image image_from(const RealArray& a, const std::string& what);
Field field_from(const ComplexArray& a, const std::string& what);
std::vector<Image> planes_from(const RealArray& a, const std::string& what);

pybind11::array_t<double> to_numpy(Image&& im);
pybind11::array_t<cplx> to_numpy(Field&& f);
pybind11::array_t<double> to_numpy(const std::vector<Image>& planes);

// A read-only view of an image that `owner` holds (no copy; owner stays alive).
pybind11::array_t<double> view_of(const Image& im, pybind11::handle owner);
pybind11::array_t<cplx> view_of(const Field& f, pybind11::handle owner);

}  // namespace nlcwfs::py
