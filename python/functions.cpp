// design, screen and propagate: the subcommands' work on numpy arrays, their
// flags (design_report.hpp, screen_options.hpp, propagate_options.hpp) as
// keywords. Warnings go through Python's warnings module.
#include <pybind11/pybind11.h>

#include "apps/nlcwfs/design_report.hpp"
#include "apps/nlcwfs/memory_limit.hpp"
#include "apps/nlcwfs/propagate_options.hpp"
#include "apps/nlcwfs/screen_options.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"
#include "python/keyword_flags.hpp"

namespace nlcwfs::py {
namespace {

namespace pyb = pybind11;
using namespace pybind11::literals;

void warn(const std::string& text) { PyErr_WarnEx(PyExc_UserWarning, text.c_str(), 1); }

pyb::dict design(pyb::handle diameter, pyb::handle wavelength, pyb::handle dr0, pyb::handle px_per_r0,
                 pyb::handle to_diameters) {
  app::DesignOptions o;
  CLI::App flags{"nlcwfs.design"};
  app::add_design_flags(&flags, o);
  parse_keywords(flags, {{"diameter", diameter},
                         {"wavelength", wavelength},
                         {"dr0", dr0},
                         {"px_per_r0", px_per_r0},
                         {"to_diameters", to_diameters}});
  const nlohmann::json j = app::design_report(o);
  for (const auto& w : j["warnings"]) warn(w.get<std::string>());
  // Through JSON text: the dict holds exactly what nlcwfs design --json prints.
  return pyb::module_::import("json").attr("loads")(j.dump());
}

pyb::array_t<double> screen(pyb::handle n, pyb::handle dx, pyb::handle r0, pyb::handle seed, pyb::handle L0,
                            pyb::handle l0, pyb::handle subharmonics, pyb::handle max_memory) {
  app::ScreenOptions o;
  CLI::App flags{"nlcwfs.screen"};
  app::add_screen_flags(&flags, o);
  app::add_memory_flag(&flags);
  parse_keywords(flags, {{"n", n},
                         {"dx", dx},
                         {"r0", r0},
                         {"seed", seed},
                         {"L0", L0},
                         {"l0", l0},
                         {"subharmonics", subharmonics},
                         {"max_memory", max_memory}});
  const ScreenParams p = app::screen_params(o);
  Image s;
  {
    pyb::gil_scoped_release nogil;
    s = make_phase_screen(p, o.seed);
  }
  return to_numpy(std::move(s));
}

pyb::array_t<cplx> propagate(const ComplexArray& field, pyb::handle z, pyb::handle dx, pyb::handle wavelength,
                             pyb::handle fft, pyb::handle band_limit, pyb::handle max_memory) {
  app::PropagateOptions o;
  CLI::App flags{"nlcwfs.propagate"};
  app::add_propagate_flags(&flags, o);
  app::add_memory_flag(&flags);
  parse_keywords(flags, {{"z", z},
                         {"dx", dx},
                         {"wavelength", wavelength},
                         {"fft", fft},
                         {"band_limit", band_limit},
                         {"max_memory", max_memory}});
  app::check_propagate_flags(o);
  if (field.ndim() == 2) app::check_memory(app::propagation_bytes(field.shape(0)), "propagate of field");
  const Field u = field_from(field, "field");
  if (u.rows() != u.cols())
    throw std::invalid_argument("field: " + std::to_string(u.rows()) + " x " + std::to_string(u.cols()) +
                                "; allowed: a square (N, N) array");
  app::Propagated r;
  {
    pyb::gil_scoped_release nogil;
    r = app::propagate_checked(u, o, "field");
  }
  for (const auto& w : r.warnings) warn(w);
  return to_numpy(std::move(r.field));
}

}  // namespace

void bind_functions(pyb::module_& m) {
  const pyb::none unset;
  m.def("design", &design,
        "The design calculator: nlcwfs design --json as a dict (plane distances, pitch, grid, conversion table).",
        pyb::kw_only(), "diameter"_a = unset, "wavelength"_a = unset, "dr0"_a = unset, "px_per_r0"_a = unset,
        "to_diameters"_a = unset);
  m.def("screen", &screen,
        "A phase screen in rad, (n, n) float64, the same bits as nlcwfs screen with these flags.", "n"_a, "dx"_a,
        "r0"_a, pyb::kw_only(), "seed"_a = unset, "L0"_a = unset, "l0"_a = unset, "subharmonics"_a = unset,
        "max_memory"_a = unset);
  m.def("propagate", &propagate,
        "The complex field (N, N) propagated by z (angular spectrum), the same bits as nlcwfs propagate.", "field"_a,
        "z"_a, "dx"_a, "wavelength"_a = unset, pyb::kw_only(), "fft"_a = unset, "band_limit"_a = unset,
        "max_memory"_a = unset);
}

}  // namespace nlcwfs::py
