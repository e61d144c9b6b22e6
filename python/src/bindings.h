#pragma once
// What the binding files share: turning library errors into Python exceptions, JSON into
// Python objects, and Python values into the learner's inputs.

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "hybridcat/core/action_set.h"
#include "hybridcat/core/error.h"
#include "hybridcat/core/result.h"
#include "hybridcat/core/schema.h"
#include "hybridcat/knowledge/experience.h"
#include "hybridcat/knowledge/learner_options.h"

namespace hybridcat::python {

namespace py = pybind11;

/// A library Error on its way to Python, where it becomes the exception class of its code
/// (hybridcat.InvalidArgumentError, ...), all subclasses of hybridcat.Error.
struct LibraryError {
  Error error;
};

/// Creates the exception classes in `module` and translates LibraryError into them.
void registerErrors(py::module_& module);

[[noreturn]] inline void raise(Error error) { throw LibraryError{std::move(error)}; }

/// The value of a Result, or its error raised as the Python exception of its code.
template <typename T>
T valueOr(Result<T> result) {
  if (!result) raise(result.error());
  return std::move(*result);
}
inline void check(const Status& status) {
  if (!status) raise(status.error());
}

/// JSON as Python objects (dict, list, str, int, float, bool, None) and back.
py::object toPython(const nlohmann::json& json);
nlohmann::json fromPython(const py::handle& object);

/// One object's values for `schema`: a dict of feature name to a sequence (list, tuple, numpy
/// array) of its characteristics' values, or one flat sequence in schema order.
std::vector<double> objectValues(const py::handle& values, const Schema& schema);

/// A reward in [-1, 1]: a word the library understands ("+", "positive", "bad", "0.5", ...),
/// True/False (1, -1), or a number.
double rewardFrom(const py::handle& reward);

/// Options given as a LearnerOptions or a preset's name ("default", "relearning", ...).
knowledge::LearnerOptions optionsFrom(const py::handle& options);

/// A schema from a dict of feature name to characteristic names; an action set from names.
Schema schemaFrom(const py::handle& features);
ActionSet actionsFrom(const py::handle& names);
py::dict schemaToPython(const Schema& schema);

void bindOptions(py::module_& module);
void bindLearner(py::module_& module);
void bindPerception(py::module_& module);
void bindSession(py::module_& module);
void bindSorting(py::module_& module);
void bindWcst(py::module_& module);

}  // namespace hybridcat::python
