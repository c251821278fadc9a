// The pieces of the Python module _drft, one file each; module.cpp calls every bind_* once.
// The bindings only translate: configs, overrides and results go through the same library
// functions as the CLI (tools/), so a run from Python equals the same run from `drft`.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace drft::python {

namespace py = pybind11;

// A loaded config: the JSON document and the folder its relative paths are relative to.
struct ConfigDoc {
  nlohmann::json root;
  std::string dir;  // "" for a config made in Python: relative paths are relative to the working directory
};

// `doc` with the overrides applied (apply_overrides: the CLI's --unset, then --set, in order).
nlohmann::json with_overrides(const ConfigDoc& doc, const std::vector<std::string>& sets,
                              const std::vector<std::string>& unsets);

void bind_errors(py::module_& m);
void bind_config(py::module_& m);
void bind_units(py::module_& m);
void bind_medium(py::module_& m);
void bind_impact(py::module_& m);
void bind_map(py::module_& m);
void bind_dem(py::module_& m);
void bind_dem_map(py::module_& m);
void bind_calibrate(py::module_& m);

}  // namespace drft::python
