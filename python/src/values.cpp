// Python values as the learner's inputs: objects, rewards, options, schemas and action sets.
// Every refusal names what was given and what was expected.

#include <pybind11/stl.h>

#include <cmath>

#include "bindings.h"

namespace hybridcat::python {
namespace {

std::string typeName(const py::handle& object) {
  return py::str(py::type::of(object).attr("__name__"));
}

bool isText(const py::handle& object) {
  return py::isinstance<py::str>(object) || py::isinstance<py::bytes>(object);
}

// A sequence of numbers (list, tuple, numpy array of any numeric dtype).
std::vector<double> numbers(const py::handle& sequence, const std::string& what) {
  if (isText(sequence) || !py::isinstance<py::sequence>(sequence)) {
    if (!py::hasattr(sequence, "__len__") || !py::hasattr(sequence, "__getitem__") ||
        isText(sequence)) {
      raise({ErrorCode::InvalidInput,
             what + ": expected a sequence of numbers, got " + typeName(sequence)});
    }
  }
  std::vector<double> values;
  for (const auto& item : sequence) {
    try {
      values.push_back(item.cast<double>());
    } catch (const py::cast_error&) {
      raise({ErrorCode::InvalidInput,
             what + ": " + std::string(py::repr(item)) + " is not a number"});
    }
  }
  return values;
}

}  // namespace

std::vector<double> objectValues(const py::handle& values, const Schema& schema) {
  if (!py::isinstance<py::dict>(values)) return numbers(values, "object values");
  const auto dict = values.cast<py::dict>();
  std::vector<double> flat;
  flat.reserve(schema.valueCount());
  for (const Feature& feature : schema.features()) {
    if (!dict.contains(feature.name)) {
      raise({ErrorCode::InvalidInput, "object values: feature '" + feature.name +
                                          "' is missing (the schema is " + schema.describe() +
                                          ")"});
    }
    auto part = numbers(dict[py::str(feature.name)], "feature '" + feature.name + "'");
    if (part.size() != feature.characteristics.size()) {
      raise({ErrorCode::InvalidInput, "feature '" + feature.name + "': expected " +
                                          std::to_string(feature.characteristics.size()) +
                                          " values, got " + std::to_string(part.size())});
    }
    flat.insert(flat.end(), part.begin(), part.end());
  }
  for (const auto& [key, value] : dict) {
    const std::string name = py::str(key);
    if (!schema.findFeature(name)) {
      raise({ErrorCode::InvalidInput, "object values: unknown feature '" + name +
                                          "' (the schema is " + schema.describe() + ")"});
    }
  }
  return flat;
}

double rewardFrom(const py::handle& reward) {
  if (py::isinstance<py::str>(reward))
    return valueOr(knowledge::parseRewardValue(reward.cast<std::string>()));
  if (py::isinstance<py::bool_>(reward)) return reward.cast<bool>() ? 1.0 : -1.0;
  if (!isText(reward) && py::hasattr(reward, "__float__")) {
    const double value = reward.cast<double>();
    if (value >= -1.0 && value <= 1.0) return value;
    raise({ErrorCode::InvalidArgument, "reward " + std::string(py::repr(reward)) +
                                           ": a reward is a number in [-1, 1], True or False, "
                                           "or a word such as '+', '-', 'positive', 'neutral'"});
  }
  raise({ErrorCode::InvalidArgument,
         "reward: expected a word, a bool or a number in [-1, 1], got " + typeName(reward)});
}

knowledge::LearnerOptions optionsFrom(const py::handle& options) {
  if (py::isinstance<py::str>(options)) {
    return valueOr(knowledge::LearnerOptions::preset(options.cast<std::string>()));
  }
  try {
    return options.cast<knowledge::LearnerOptions>();
  } catch (const py::cast_error&) {
    raise({ErrorCode::InvalidArgument,
           "options: expected a LearnerOptions or a preset's name, got " + typeName(options)});
  }
}

Schema schemaFrom(const py::handle& features) {
  if (!py::isinstance<py::dict>(features)) {
    raise({ErrorCode::InvalidArgument,
           "schema: expected a dict of feature name to characteristic names, got " +
               typeName(features)});
  }
  std::vector<Feature> list;
  for (const auto& [name, characteristics] : features.cast<py::dict>()) {
    if (!py::isinstance<py::str>(name) || isText(characteristics) ||
        !py::isinstance<py::sequence>(characteristics)) {
      raise({ErrorCode::InvalidArgument,
             "schema: each feature's name is a str and its characteristics a list of str"});
    }
    list.push_back({name.cast<std::string>(), characteristics.cast<std::vector<std::string>>()});
  }
  return valueOr(Schema::create(std::move(list)));
}

ActionSet actionsFrom(const py::handle& names) {
  if (isText(names) || !py::isinstance<py::sequence>(names)) {
    raise({ErrorCode::InvalidArgument,
           "actions: expected a list of action names, got " + typeName(names)});
  }
  return valueOr(ActionSet::create(names.cast<std::vector<std::string>>()));
}

py::dict schemaToPython(const Schema& schema) {
  py::dict dict;
  for (const Feature& feature : schema.features()) {
    dict[py::str(feature.name)] = py::cast(feature.characteristics);
  }
  return dict;
}

}  // namespace hybridcat::python
