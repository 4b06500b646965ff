// The parts of the nlcwfs module, each registered by its own file.
#pragma once

#include <pybind11/pybind11.h>

namespace nlcwfs::py {

void bind_functions(pybind11::module_& m);  // design, screen, propagate (functions.cpp)
void bind_sensor(pybind11::module_& m);     // Sensor, Reconstruction, Score (sensor.cpp)

}  // namespace nlcwfs::py
