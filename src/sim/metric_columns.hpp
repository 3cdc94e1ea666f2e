#pragma once
// The metric schema, once: every scalar a run and a UAV of it are measured by (sim/metrics.hpp),
// with its unit, type, whether it is deterministic, and what it means. The result JSON, the
// results store's columns and its CSVs, the simulate table, the study's columns.json (what the
// report reads) and the README's metric table (checked by a test) all follow this table.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "sim/metrics.hpp"

namespace uavca {

enum class ColumnType { kInteger, kReal, kText, kBool };
[[nodiscard]] std::string_view to_string(ColumnType type);

// One value of a column: nothing (JSON null, SQL NULL, an empty CSV cell), or a value of the
// column's type (a bool as an integer 0/1).
using ColumnValue = std::variant<std::monostate, std::int64_t, double, std::string>;

template <class Row>
struct MetricColumn {
  std::string_view name;
  std::string_view unit;  // empty for a count of things named by the name, or a ratio
  ColumnType type;
  // False for what depends on the machine (the planning times): the rest is the same on every
  // run of the same scenario and parameters.
  bool deterministic;
  std::string_view description;
  ColumnValue (*value)(const Row&);
  // The row's field set from a value of the column, as the result JSON is read back; throws
  // std::invalid_argument for a value the field cannot hold (null where it cannot be null).
  // nullptr for a column worked out from others, which nothing reads back.
  void (*assign)(Row&, const ColumnValue&);
  // Whether the column may be empty (null): an optional field, the least separation of a run
  // with one UAV (infinite), a text that may be left unsaid.
  bool nullable;
  // Where the column appears besides the results store: the result JSON under this key (empty:
  // not there), and the store (false: a run key the store has as its own column).
  std::string_view json_key;
  bool stored = true;
  std::string_view sql_constraint = {};  // e.g. "NOT NULL", after the column's SQL type
};

using RunColumn = MetricColumn<RunMetrics>;
using UavColumn = MetricColumn<UavOutcome>;

// The per-run metrics, in the store's column order.
[[nodiscard]] std::span<const RunColumn> run_metric_columns();
// The per-UAV metrics, in the store's column order.
[[nodiscard]] std::span<const UavColumn> uav_metric_columns();

// The SQL type a column is stored as.
[[nodiscard]] std::string_view sql_type(ColumnType type);

}  // namespace uavca
