#pragma once
// Named parameters over plain structs. A struct keeps its defaults in-class; a ParamTable names
// each field with its unit, valid range and a one-line doc, so that `--set key=value` can be
// checked (unknown keys and out-of-range values rejected, naming the key) and `uavca planners`
// can list every parameter with its default.
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "core/error.hpp"

namespace uavca {

struct ParamInfo {
  std::string name;
  std::string unit;
  std::string range;  // e.g. "[0, 100]" or "cell|distance"
  std::string value;  // the value in the struct it was described from (the default)
  std::string doc;
};

// A key=value override as given on the command line, before it is checked.
struct ParamOverride {
  std::string key;
  std::string value;
};

// Parses "key=value"; throws InputError naming the text when there is no '='.
[[nodiscard]] ParamOverride parse_override(std::string_view text);

// Strict number parsing: the whole text must be a finite number.
[[nodiscard]] double parse_finite_double(std::string_view key, std::string_view text);
[[nodiscard]] std::string format_number(double value);
// The InputError for a bad parameter: "parameter 'key': what".
[[noreturn]] void throw_param_error(std::string_view key, std::string_view what);

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

template <class P>
class ParamTable {
 public:
  ParamTable& real(std::string_view name, double P::*field, std::string_view unit, double min,
                   double max, std::string_view doc) {
    entries_.push_back({std::string(name), unit, doc, min, max, field, {}});
    return *this;
  }
  ParamTable& integer(std::string_view name, int P::*field, std::string_view unit, int min, int max,
                      std::string_view doc) {
    entries_.push_back({std::string(name), unit, doc, double(min), double(max), field, {}});
    return *this;
  }
  ParamTable& flag(std::string_view name, bool P::*field, std::string_view doc) {
    entries_.push_back({std::string(name), "", doc, 0, 1, field, {}});
    return *this;
  }
  // An enumerated parameter of enum type E: `choices` names E's enumerators in their order
  // (0, 1, ...), and the text is the name.
  template <class E>
  requires std::is_enum_v<E> ParamTable& choice(std::string_view name, E P::*field,
                                                std::vector<std::string_view> choices,
                                                std::string_view doc) {
    const Choice c{[field](const P& p) { return std::size_t(p.*field); },
                   [field](P& p, std::size_t i) { p.*field = E(i); }};
    entries_.push_back(
        {std::string(name), "", doc, 0, double(choices.size() - 1), c, std::move(choices)});
    return *this;
  }
  // The same entries under other names: each of `from`'s, its name prefixed with `prefix`.
  // Fields of a base struct are fields of P.
  template <class Q>
  requires std::is_base_of_v<Q, P> ParamTable& add(const ParamTable<Q>& from,
                                                   std::string_view prefix);

  [[nodiscard]] bool has(std::string_view name) const { return find(name) != nullptr; }

  // Sets one field from text; throws InputError naming the key on a bad value.
  void set(P& params, std::string_view name, std::string_view text) const {
    const Entry* e = find(name);
    if (e == nullptr) throw_param_error(name, "unknown parameter");
    if (const auto* c = std::get_if<Choice>(&e->field)) {
      for (std::size_t i = 0; i < e->choices.size(); ++i) {
        if (e->choices[i] == text) {
          c->set(params, i);
          return;
        }
      }
      throw_param_error(name, "'" + std::string(text) + "' is not one of " + range_text(*e));
    }
    if (std::holds_alternative<bool P::*>(e->field)) {
      if (text == "true" || text == "1")
        params.*std::get<bool P::*>(e->field) = true;
      else if (text == "false" || text == "0")
        params.*std::get<bool P::*>(e->field) = false;
      else
        throw_param_error(name, "expected true or false, got '" + std::string(text) + "'");
      return;
    }
    const double v = parse_finite_double(name, text);
    if (v < e->min || v > e->max) {
      throw_param_error(name, std::string(text) + " is out of range " + range_text(*e));
    }
    if (std::holds_alternative<int P::*>(e->field)) {
      if (v != std::floor(v)) {
        throw_param_error(name, "expected an integer, got '" + std::string(text) + "'");
      }
      params.*std::get<int P::*>(e->field) = int(v);
    } else {
      params.*std::get<double P::*>(e->field) = v;
    }
  }

  // A struct built in code is checked the way text is: each value goes through set() as the
  // text describe() gives it, so the two checks cannot disagree. Throws InputError naming the
  // first value out of its range or not finite, or a choice holding no named enumerator.
  void check(const P& params) const {
    for (const ParamInfo& info : describe(params)) {
      P scratch;
      set(scratch, info.name, info.value);
    }
  }

  [[nodiscard]] std::string value_text(const P& params, std::string_view name) const {
    const Entry* e = find(name);
    return e == nullptr ? std::string() : value_of(*e, params);
  }

  [[nodiscard]] std::vector<ParamInfo> describe(const P& params) const {
    std::vector<ParamInfo> out;
    out.reserve(entries_.size());
    for (const auto& e : entries_) {
      out.push_back({std::string(e.name), std::string(e.unit), range_text(e), value_of(e, params),
                     std::string(e.doc)});
    }
    return out;
  }

 private:
  template <class>
  friend class ParamTable;

  // An enum field, seen through its enumerator's index.
  struct Choice {
    std::function<std::size_t(const P&)> get;
    std::function<void(P&, std::size_t)> set;
  };
  using Field = std::variant<double P::*, int P::*, bool P::*, Choice>;
  struct Entry {
    std::string name;
    std::string_view unit, doc;
    double min, max;
    Field field;
    std::vector<std::string_view> choices;
  };

  const Entry* find(std::string_view name) const {
    for (const auto& e : entries_) {
      if (e.name == name) return &e;
    }
    return nullptr;
  }

  static std::string range_text(const Entry& e) {
    if (!e.choices.empty()) {
      std::string s;
      for (std::size_t i = 0; i < e.choices.size(); ++i) {
        if (i) s += "|";
        s += e.choices[i];
      }
      return s;
    }
    if (std::holds_alternative<bool P::*>(e.field)) return "true|false";
    return "[" + format_number(e.min) + ", " + format_number(e.max) + "]";
  }

  static std::string value_of(const Entry& e, const P& params) {
    if (const auto* c = std::get_if<Choice>(&e.field)) {
      const std::size_t i = c->get(params);
      return i < e.choices.size() ? std::string(e.choices[i])
                                  : "(enumerator " + std::to_string(i) + ")";
    }
    if (auto* b = std::get_if<bool P::*>(&e.field)) return params.**b ? "true" : "false";
    if (auto* i = std::get_if<int P::*>(&e.field)) return std::to_string(params.**i);
    return format_number(params.*std::get<double P::*>(e.field));
  }

  std::vector<Entry> entries_;
};

template <class P>
template <class Q>
requires std::is_base_of_v<Q, P> ParamTable<P>
&ParamTable<P>::add(const ParamTable<Q>& from, std::string_view prefix) {
  for (const auto& e : from.entries_) {
    Field field = std::visit(
        [](const auto& f) -> Field {
          using F = std::decay_t<decltype(f)>;
          if constexpr (std::is_same_v<F, typename ParamTable<Q>::Choice>) {
            return Choice{[get = f.get](const P& p) { return get(p); },
                          [set = f.set](P& p, std::size_t i) { set(p, i); }};
          } else {
            return f;  // a pointer to a member of Q is one to a member of P
          }
        },
        e.field);
    entries_.push_back(
        {std::string(prefix) + e.name, e.unit, e.doc, e.min, e.max, std::move(field), e.choices});
  }
  return *this;
}

}  // namespace uavca
