// Media: the files of data/media/, loaded and written as the solver and `drft calibrate` do.
#include "bindings.hpp"

#include "drft/common/atomic_file.hpp"
#include "drft/common/config_reader.hpp"
#include "drft/solver/medium.hpp"

namespace drft::python {

void bind_medium(py::module_& m) {
  py::class_<Medium>(m, "Medium", "A granular medium: alpha model, lambda, bulk density, provenance.")
      .def_static("load", &load_medium_file, py::arg("path"),
                  "Load a medium file (data/media/*.json); errors name the file and the key.")
      .def_static(
          "parse",
          [](const std::string& text, const std::string& dir) {
            return resolve_medium(parse_json_text(text, "medium"), "medium", dir);
          },
          py::arg("text"), py::arg("dir") = "",
          "A medium from JSON text: an object (a medium file's content), a file path or a preset name.")
      .def("text", [](const Medium& md) { return medium_to_json(md).dump(2) + "\n"; },
           "The medium file's content (JSON text, as `drft calibrate` writes it).")
      .def("save", [](const Medium& md, const std::string& path) {
        write_file_atomic(path, medium_to_json(md).dump(2) + "\n");
      }, py::arg("path"), "Write the medium file atomically.")
      .def_readonly("name", &Medium::name)
      .def_readonly("lambda_", &Medium::lambda, "Inertial coefficient lambda [-].")
      .def_readonly("lambda_exponent", &Medium::lambda_exponent,
                    "Speed-dependent lambda: lambda (u / lambda_reference_froude)^-lambda_exponent (0: constant).")
      .def_readonly("lambda_reference_froude", &Medium::lambda_reference_froude,
                    "Normal speed / sqrt(g R) at which the speed-dependent lambda equals lambda_.")
      .def_readonly("bulk_density_kgpm3", &Medium::bulk_density_kgpm3, "Bulk density rho [kg/m^3].")
      .def_readonly("source", &Medium::source, "The file it was loaded from ('' when inline).")
      .def_property_readonly("zeta0_kgpm3", &Medium::zeta0, "alpha0_z(0, 90 deg) [kg/m^3].");
}

}  // namespace drft::python
