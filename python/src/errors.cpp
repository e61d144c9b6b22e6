// Library errors as Python exceptions: one class per ErrorCode, all under hybridcat.Error, each
// also a subclass of the built-in exception a Python user would catch for it.

#include <Python.h>

#include <array>
#include <string_view>

#include "bindings.h"

namespace hybridcat::python {
namespace {

struct ErrorClass {
  ErrorCode code;
  const char* name;
  PyObject* builtin;  // the second base, besides hybridcat.Error
  PyObject* type = nullptr;
};

std::array<ErrorClass, 6>& errorClasses() {
  static std::array<ErrorClass, 6> classes{{
      {ErrorCode::InvalidArgument, "InvalidArgumentError", PyExc_ValueError},
      {ErrorCode::InvalidInput, "InvalidInputError", PyExc_ValueError},
      {ErrorCode::ParseError, "ParseError", PyExc_ValueError},
      {ErrorCode::IoError, "IoError", PyExc_OSError},
      {ErrorCode::Unsupported, "UnsupportedError", PyExc_ValueError},
      {ErrorCode::NoObject, "NoObjectError", PyExc_ValueError},
  }};
  return classes;
}

}  // namespace

void registerErrors(py::module_& module) {
  const std::string prefix = "hybridcat.";
  PyObject* base = PyErr_NewExceptionWithDoc(
      (prefix + "Error").c_str(),
      "A failure of hybridcat on real input; `code` names its kind ('invalid-argument', ...).",
      PyExc_Exception, nullptr);
  if (base == nullptr) throw py::error_already_set();
  module.add_object("Error", py::handle(base));
  for (ErrorClass& error : errorClasses()) {
    py::tuple bases = py::make_tuple(py::handle(base), py::handle(error.builtin));
    error.type = PyErr_NewException((prefix + error.name).c_str(), bases.ptr(), nullptr);
    if (error.type == nullptr) throw py::error_already_set();
    module.add_object(error.name, py::handle(error.type));
  }
  // pybind11 takes a translator of exactly this signature, the pointer by value.
  // NOLINTNEXTLINE(performance-unnecessary-value-param)
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const LibraryError& e) {
      for (const ErrorClass& error : errorClasses()) {
        if (error.code != e.error.code) continue;
        py::object instance = py::reinterpret_steal<py::object>(
            PyObject_CallFunction(error.type, "s", e.error.message.c_str()));
        if (!instance) return;  // the call set its own exception
        instance.attr("code") = std::string(toString(e.error.code));
        PyErr_SetObject(error.type, instance.ptr());
        return;
      }
      PyErr_SetString(PyExc_RuntimeError, e.error.message.c_str());
    }
  });
}

}  // namespace hybridcat::python
