#include "json_bridge.hpp"

#include <string>

namespace py = pybind11;

namespace uavca::python {

nlohmann::json to_json(py::handle value, std::string_view where) {
  if (value.is_none()) return nullptr;
  // bool before int: Python's bool is an int.
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) return value.cast<long long>();
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    nlohmann::json object = nlohmann::json::object();
    for (const auto& [k, v] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k)) {
        throw py::type_error(std::string(where) + ": keys must be strings, got " +
                             py::repr(k).cast<std::string>());
      }
      const std::string key = k.cast<std::string>();
      object[key] = to_json(v, std::string(where) + "." + key);
    }
    return object;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    nlohmann::json array = nlohmann::json::array();
    std::size_t i = 0;
    for (const auto& v : value) {
      array.push_back(to_json(v, std::string(where) + "[" + std::to_string(i++) + "]"));
    }
    return array;
  }
  // numpy arrays and scalars, without depending on numpy here: what they say they are.
  if (py::hasattr(value, "tolist") && py::hasattr(value, "dtype")) {
    return to_json(value.attr("tolist")(), where);
  }
  throw py::type_error(std::string(where) + ": expected a number, string, list or dict, got " +
                       py::str(py::type::of(value).attr("__name__")).cast<std::string>());
}

py::object to_python(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(value.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(value.get<long long>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(value.get<unsigned long long>());
    case nlohmann::json::value_t::number_float:
      return py::float_(value.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(value.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list list;
      for (const auto& v : value) list.append(to_python(v));
      return list;
    }
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (const auto& [k, v] : value.items()) dict[py::str(k)] = to_python(v);
      return dict;
    }
    default:
      return py::none();
  }
}

}  // namespace uavca::python
