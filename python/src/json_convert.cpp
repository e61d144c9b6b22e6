// The library's JSON encodings (knowledge, summaries, episodes) handed to Python as plain
// objects, so that a Python user gets exactly what `--json` prints, as dicts and lists.

#include <cmath>

#include "bindings.h"

namespace hybridcat::python {

py::object toPython(const nlohmann::json& json) {
  switch (json.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(json.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(json.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(json.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(json.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(json.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list list;
      for (const auto& item : json) list.append(toPython(item));
      return list;
    }
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (const auto& [key, value] : json.items()) dict[py::str(key)] = toPython(value);
      return dict;
    }
    case nlohmann::json::value_t::binary:
    case nlohmann::json::value_t::discarded:
      break;
  }
  return py::none();
}

nlohmann::json fromPython(const py::handle& object) {
  if (object.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(object)) return object.cast<bool>();
  if (py::isinstance<py::int_>(object)) {
    const auto value = object.cast<py::int_>();
    if (py::int_(0) <= value) return value.cast<std::uint64_t>();
    return value.cast<std::int64_t>();
  }
  if (py::isinstance<py::float_>(object)) return object.cast<double>();
  if (py::isinstance<py::str>(object)) return object.cast<std::string>();
  if (py::isinstance<py::dict>(object)) {
    nlohmann::json json = nlohmann::json::object();
    for (const auto& [key, value] : object.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key)) {
        raise({ErrorCode::InvalidInput,
               "a dict key is " + std::string(py::str(py::type::of(key).attr("__name__"))) +
                   ", not str: JSON keys are strings"});
      }
      json[key.cast<std::string>()] = fromPython(value);
    }
    return json;
  }
  if (py::isinstance<py::list>(object) || py::isinstance<py::tuple>(object)) {
    nlohmann::json json = nlohmann::json::array();
    for (const auto& item : object) json.push_back(fromPython(item));
    return json;
  }
  // numpy scalars and other numbers
  if (py::hasattr(object, "__float__") && !py::isinstance<py::str>(object)) {
    return object.cast<double>();
  }
  raise({ErrorCode::InvalidInput, "a " +
                                      std::string(py::str(py::type::of(object).attr("__name__"))) +
                                      " cannot be stored as JSON"});
}

}  // namespace hybridcat::python
