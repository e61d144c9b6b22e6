// hybridcat.LearnerOptions: the learner's options by name, as `hybridcat params` lists them.

#include <pybind11/operators.h>
#include <pybind11/stl.h>

#include "bindings.h"

namespace hybridcat::python {
namespace {

using knowledge::LearnerOptions;

const knowledge::ParameterInfo& parameterInfo(const std::string& name) {
  for (const auto& info : knowledge::learnerParameters()) {
    if (info.name == name) return info;
  }
  // getParameter() words the error the same way for every unknown name.
  (void)valueOr(knowledge::getParameter(LearnerOptions{}, name));
  raise({ErrorCode::InvalidArgument, "unknown option '" + name + "'"});
}

py::object getOption(const LearnerOptions& options, const std::string& name) {
  const std::string text = valueOr(knowledge::getParameter(options, name));
  if (parameterInfo(name).numeric) return py::float_(std::stod(text));
  return py::str(text);
}

void setOption(LearnerOptions& options, const std::string& name, const py::handle& value) {
  const auto& info = parameterInfo(name);
  std::string text;
  if (info.numeric) {
    if (py::isinstance<py::str>(value) || py::isinstance<py::bool_>(value) ||
        !py::hasattr(value, "__float__")) {
      raise({ErrorCode::InvalidArgument,
             name + ": expected a number, got " + std::string(py::repr(value))});
    }
    text = py::repr(py::float_(value.cast<double>()));  // the shortest text that round-trips
  } else {
    if (!py::isinstance<py::str>(value)) {
      raise({ErrorCode::InvalidArgument,
             name + ": expected the name of a reading, got " + std::string(py::repr(value))});
    }
    text = value.cast<std::string>();
  }
  check(knowledge::setParameter(options, name, text));
}

py::dict optionsToDict(const LearnerOptions& options) {
  py::dict dict;
  for (const auto& info : knowledge::learnerParameters()) {
    dict[py::str(info.name)] = getOption(options, info.name);
  }
  return dict;
}

LearnerOptions optionsFromDict(const py::dict& values, LearnerOptions options) {
  for (const auto& [name, value] : values) setOption(options, py::str(name), value);
  return options;
}

py::dict parameterToDict(const knowledge::ParameterInfo& info) {
  py::dict dict;
  dict["name"] = info.name;
  dict["description"] = info.description;
  dict["group"] = info.group;
  dict["numeric"] = info.numeric;
  if (info.numeric) {
    dict["min"] = info.min;
    dict["max"] = info.max;
  } else {
    dict["choices"] = info.choices;
  }
  dict["acts_only_with"] = info.acts_only_with;
  return dict;
}

}  // namespace

void bindOptions(py::module_& module) {
  py::class_<LearnerOptions>(module, "LearnerOptions", R"(
Everything that shapes a learner: the paper's parameters and the readings of what the paper
leaves open, by the names `hybridcat params` lists.

    opts = hybridcat.LearnerOptions.preset("default")
    opts["theta_mc"] = 0.5
    opts["merge_evidence"] = "similarity"

A value out of range or an unknown name raises InvalidArgumentError with the library's message;
the options are then unchanged.)")
      .def(py::init<>(), "hybridcat's defaults (the preset 'default').")
      .def(py::init([](const py::dict& values) {
             return optionsFromDict(values, LearnerOptions::defaults());
           }),
           py::arg("values"), "The defaults with the given options set, e.g. {'theta_mc': 0.5}.")
      .def_static(
          "preset", [](const std::string& name) { return valueOr(LearnerOptions::preset(name)); },
          py::arg("name"), "A named configuration: 'default', 'reference' or 'relearning'.")
      .def_static("presets", &LearnerOptions::presetNames, "The names preset() knows.")
      .def_static(
          "names",
          [] {
            std::vector<std::string> names;
            for (const auto& info : knowledge::learnerParameters()) names.push_back(info.name);
            return names;
          },
          "Every option's name, in a stable order.")
      .def_static(
          "parameters",
          [] {
            py::list list;
            for (const auto& info : knowledge::learnerParameters()) {
              list.append(parameterToDict(info));
            }
            return list;
          },
          "Every option described: name, description, group, numeric, min/max or choices.")
      .def("__getitem__", &getOption, py::arg("name"),
           "A numeric option as float, a reading as its name.")
      .def("__setitem__", &setOption, py::arg("name"), py::arg("value"),
           "Sets one option; refuses an unknown name or a value out of range.")
      .def("__contains__",
           [](const LearnerOptions&, const std::string& name) {
             for (const auto& info : knowledge::learnerParameters()) {
               if (info.name == name) return true;
             }
             return false;
           })
      .def("__iter__",
           [](const LearnerOptions& options) { return py::iter(py::list(optionsToDict(options))); })
      .def("__len__", [](const LearnerOptions&) { return knowledge::learnerParameters().size(); })
      .def("to_dict", &optionsToDict, "Every option and its value.")
      .def(
          "update",
          [](LearnerOptions& options, const py::dict& values) {
            options = optionsFromDict(values, options);
          },
          py::arg("values"), "Sets several options at once; on an error none is set.")
      .def("copy", [](const LearnerOptions& options) { return options; })
      .def("__copy__", [](const LearnerOptions& options) { return options; })
      .def(
          "__deepcopy__", [](const LearnerOptions& options, const py::dict&) { return options; },
          py::arg("memo"))
      .def(py::self == py::self)  // NOLINT(misc-redundant-expression)
      .def("__repr__",
           [](const LearnerOptions& options) {
             std::string text = "LearnerOptions({";
             bool first = true;
             for (const auto& [name, value] : optionsToDict(options)) {
               text += (first ? "" : ", ") + std::string(py::repr(name)) + ": " +
                       std::string(py::repr(value));
               first = false;
             }
             return text + "})";
           })
      .def(py::pickle([](const LearnerOptions& options) { return optionsToDict(options); },
                      [](const py::dict& values) {
                        return optionsFromDict(values, LearnerOptions::defaults());
                      }));
}

}  // namespace hybridcat::python
