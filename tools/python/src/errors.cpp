// The library's exceptions as Python exceptions: ConfigError (a ValueError with .path, the JSON
// path it names), RuntimeFailure (a RuntimeError) for any other drft::Error.
#include "bindings.hpp"

#include "drft/common/cancel.hpp"
#include "drft/common/error.hpp"

namespace drft::python {

namespace {

PyObject* g_config_error = nullptr;
PyObject* g_runtime_failure = nullptr;

void raise_config_error(const ConfigError& e) {
  py::object type = py::reinterpret_borrow<py::object>(g_config_error);
  py::object error = type(e.what());
  error.attr("path") = e.path();
  PyErr_SetObject(g_config_error, error.ptr());
}

}  // namespace

void bind_errors(py::module_& m) {
  g_config_error = PyErr_NewExceptionWithDoc(
      "drft.ConfigError",
      "A bad config or override: the message names the JSON path, the value and the rule, as the CLI's "
      "'error: ...' line does; .path is that JSON path (or the file name).",
      PyExc_ValueError, nullptr);
  g_runtime_failure = PyErr_NewExceptionWithDoc(
      "drft.RuntimeFailure",
      "A run that failed at run time (solver failure, a numerical routine, a file that cannot be written): the "
      "CLI's exit status 3.",
      PyExc_RuntimeError, nullptr);
  m.attr("ConfigError") = py::handle(g_config_error);
  m.attr("RuntimeFailure") = py::handle(g_runtime_failure);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      raise_config_error(e);
    } catch (const InterruptedError& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    } catch (const Error& e) {
      PyErr_SetString(g_runtime_failure, e.what());
    }
  });
}

}  // namespace drft::python
