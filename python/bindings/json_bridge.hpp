#pragma once
// Python values to JSON and back, so that what Python hands the module is read by the same
// readers as the files the command line reads (the scenario's validation and messages), and
// what the module hands back has the keys the command line prints.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string_view>

namespace uavca::python {

// None, bool, int, float, str, dicts with str keys, lists, tuples, and numpy arrays and scalars
// (by their tolist() and item()). A NaN stays a number, for the reader to refuse by name.
// TypeError naming `where` (a path like "uavs[2].start") for anything else.
[[nodiscard]] nlohmann::json to_json(pybind11::handle value, std::string_view where = "value");

[[nodiscard]] pybind11::object to_python(const nlohmann::json& value);

}  // namespace uavca::python
