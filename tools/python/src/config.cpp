// Config documents: a JSON file read as the CLI reads it, or JSON text made in Python.
#include "bindings.hpp"

#include <filesystem>

#include <pybind11/stl.h>

#include "drft/common/config_reader.hpp"
#include "drft/common/overrides.hpp"

namespace drft::python {

nlohmann::json with_overrides(const ConfigDoc& doc, const std::vector<std::string>& sets,
                              const std::vector<std::string>& unsets) {
  nlohmann::json root = doc.root;
  apply_overrides(root, sets, unsets);
  return root;
}

void bind_config(py::module_& m) {
  py::class_<ConfigDoc>(m, "ConfigDoc", "A loaded config (JSON document and the folder of its relative paths).")
      .def_static(
          "load",
          [](const std::string& path) {
            return ConfigDoc{load_json_file(path), std::filesystem::path(path).parent_path().string()};
          },
          py::arg("path"), "Read a JSON config file as `drft` reads it (errors name the file and line).")
      .def_static(
          "parse",
          [](const std::string& text, const std::string& dir, const std::string& origin) {
            return ConfigDoc{parse_json_text(text, origin), dir};
          },
          py::arg("text"), py::arg("dir") = "", py::arg("origin") = "config",
          "Parse JSON text; relative paths in it are relative to `dir` ('' : the working directory).")
      .def_property_readonly("dir", [](const ConfigDoc& d) { return d.dir; })
      .def(
          "text",
          [](const ConfigDoc& d, const std::vector<std::string>& sets, const std::vector<std::string>& unsets) {
            return with_overrides(d, sets, unsets).dump();
          },
          py::arg("sets") = std::vector<std::string>{}, py::arg("unsets") = std::vector<std::string>{},
          "The document as JSON text, with the overrides applied.");
}

}  // namespace drft::python
