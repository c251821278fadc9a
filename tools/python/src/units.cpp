// Gravity presets and the Froude scales (drft/common/units.hpp).
#include "bindings.hpp"

#include "drft/common/config_reader.hpp"
#include "drft/common/units.hpp"

namespace drft::python {

void bind_units(py::module_& m) {
  m.def(
      "gravity",
      [](const py::object& value) {
        const nlohmann::json j = py::isinstance<py::str>(value) ? nlohmann::json(value.cast<std::string>())
                                                                : nlohmann::json(value.cast<double>());
        return read_gravity(j, "gravity");
      },
      py::arg("value"),
      "Gravity [m/s^2] of a preset name (earth, moon, mars, bennu, ceres) or a positive number, checked as the "
      "config key `gravity` is.");
  m.def("gravity_presets", &gravity_preset_names, "The gravity preset names, comma separated.");
  m.def("gravity_name", &gravity_name, py::arg("g_mps2"), "The preset name of a gravity [m/s^2], or ''.");
  m.def("froude", &froude, py::arg("speed_mps"), py::arg("g_mps2"), py::arg("radius_m"),
        "Fr = v / sqrt(g R) [-].");
  m.def("speed_from_froude", &speed_from_froude, py::arg("froude"), py::arg("g_mps2"), py::arg("radius_m"),
        "v = Fr sqrt(g R) [m/s].");
  m.def("time_scale", &time_scale, py::arg("g_mps2"), py::arg("radius_m"), "sqrt(R / g) [s].");
  m.def("velocity_scale", &velocity_scale, py::arg("g_mps2"), py::arg("radius_m"), "sqrt(g R) [m/s].");
}

}  // namespace drft::python
