// _drft: the compiled half of the Python package drft (tools/python/drft wraps it).
#include "bindings.hpp"

PYBIND11_MODULE(_drft, m) {
  m.doc() = "drft's C++ library (DRFT impacts, behaviour maps, DEM jobs, calibration); use the package drft, which wraps it.";
  drft::python::bind_errors(m);
  drft::python::bind_config(m);
  drft::python::bind_units(m);
  drft::python::bind_medium(m);
  drft::python::bind_impact(m);
  drft::python::bind_map(m);
  drft::python::bind_dem(m);
  drft::python::bind_dem_map(m);
  drft::python::bind_calibrate(m);
}
