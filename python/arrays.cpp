// numpy <-> model arrays (arrays.hpp).
#include "python/arrays.hpp"

#include <algorithm>
#include <stdexcept>

namespace nlcwfs::py {
namespace {

namespace pyb = pybind11;

void require_dims(const pyb::array& a, int dims, const std::string& what, const std::string& shape) {
  if (a.ndim() != dims)
    throw std::invalid_argument(what + ": a " + std::to_string(a.ndim()) + "-D array; allowed: shape " + shape);
}

template <class Array, class Owned>
pyb::array_t<typename Array::Scalar> hand_over(Owned&& a) {
  auto* heap = new Owned(std::move(a));
  pyb::capsule free_it(heap, [](void* p) { delete static_cast<Owned*>(p); });
  const auto r = pyb::ssize_t(heap->rows()), c = pyb::ssize_t(heap->cols());
  using T = typename Array::Scalar;
  return pyb::array_t<T>({r, c}, {pyb::ssize_t(sizeof(T)) * c, pyb::ssize_t(sizeof(T))}, heap->data(), free_it);
}

template <class T, class A>
pyb::array_t<T> read_only_view(const A& a, pyb::handle owner) {
  const auto r = pyb::ssize_t(a.rows()), c = pyb::ssize_t(a.cols());
  pyb::array_t<T> v({r, c}, {pyb::ssize_t(sizeof(T)) * c, pyb::ssize_t(sizeof(T))}, a.data(), owner);
  v.attr("setflags")(pyb::arg("write") = false);
  return v;
}

}  // namespace

Image image_from(const RealArray& a, const std::string& what) {
  require_dims(a, 2, what, "(N, N)");
  return Eigen::Map<const Image>(a.data(), a.shape(0), a.shape(1));
}

Field field_from(const ComplexArray& a, const std::string& what) {
  require_dims(a, 2, what, "(N, N)");
  return Eigen::Map<const Field>(a.data(), a.shape(0), a.shape(1));
}

std::vector<Image> planes_from(const RealArray& a, const std::string& what) {
  require_dims(a, 3, what, "(P, N, N)");
  std::vector<Image> planes;
  const pyb::ssize_t rows = a.shape(1), cols = a.shape(2);
  for (pyb::ssize_t p = 0; p < a.shape(0); ++p)
    planes.emplace_back(Eigen::Map<const Image>(a.data(p, 0, 0), rows, cols));
  return planes;
}

pyb::array_t<double> to_numpy(Image&& im) { return hand_over<Image>(std::move(im)); }
pyb::array_t<cplx> to_numpy(Field&& f) { return hand_over<Field>(std::move(f)); }

pyb::array_t<double> to_numpy(const std::vector<Image>& planes) {
  const pyb::ssize_t p = pyb::ssize_t(planes.size());
  const pyb::ssize_t r = p ? planes[0].rows() : 0, c = p ? planes[0].cols() : 0;
  pyb::array_t<double> out({p, r, c});
  double* dst = out.mutable_data();
  for (const Image& im : planes) dst = std::copy(im.data(), im.data() + im.size(), dst);
  return out;
}

pyb::array_t<double> view_of(const Image& im, pyb::handle owner) { return read_only_view<double>(im, owner); }
pyb::array_t<cplx> view_of(const Field& f, pyb::handle owner) { return read_only_view<cplx>(f, owner); }

}  // namespace nlcwfs::py
