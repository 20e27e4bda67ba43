// The _fdmkit extension module. fdmkit::ModelError crosses as fdmkit.ModelError (a ValueError
// subclass with file, line and key attributes), fdmkit::RunError as RuntimeError, same messages.
#include "bindings.hpp"
#include "fdmkit/analysis/trim.hpp"
#include "fdmkit/io/error.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_fdmkit, m) {
  m.doc() = "fdmkit native core: aircraft and scenario loading, Simulation, batch runs, trim, linear models,\n"
            "modes, static stability and point-mass performance.";
  m.attr("__version__") = FDMKIT_VERSION;
  m.attr("git_revision") = FDMKIT_GIT_REV;
  m.attr("source_dir") = FDMKIT_SOURCE_DIR;

  // Created once and kept for the life of the process (the module holds a reference too).
  static PyObject* model_error = PyErr_NewExceptionWithDoc(
      "fdmkit.ModelError",
      "Bad user input (a model, scenario or argument): the message names the file, line, key and what\n"
      "was expected. A subclass of ValueError with attributes file, line and key.",
      PyExc_ValueError, nullptr);
  m.add_object("ModelError", py::handle(model_error));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const fdmkit::ModelError& e) {
      py::object err = py::reinterpret_steal<py::object>(
          PyObject_CallFunction(model_error, "s", e.what()));
      if (!err) return;  // the call set a Python error already
      err.attr("file") = e.file();
      err.attr("line") = e.line();
      err.attr("key") = e.key();
      PyErr_SetObject(model_error, err.ptr());
    } catch (const fdmkit::TrimError& e) {
      try {
        fdmkit::python::raise_trim_error(e.result(), e.what());  // fdmkit.TrimError with .result
      } catch (py::error_already_set& err) {
        err.restore();  // set the fdmkit.TrimError as the current Python error
      }
    } catch (const fdmkit::RunError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });

  fdmkit::python::bind_io(m);
  fdmkit::python::bind_simulation(m);
  fdmkit::python::bind_batch(m);
  fdmkit::python::bind_analysis(m);
  fdmkit::python::bind_performance(m);
  fdmkit::python::bind_compare(m);
}
