#include "io/results_store.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "sim/metric_columns.hpp"

namespace uavca {
namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "uavca-results-1";

// A column of a run's or a UAV's key, which the store holds beside the metric schema's.
struct KeyColumn {
  const char* name;
  ColumnType type;
  const char* sql;  // its SQL type and constraints
  const char* description;
  bool may_be_empty = false;  // in the CSV: an empty cell
};

// The store's tables: each run's key, then the metric schema's columns (sim/metric_columns.hpp),
// then the course (a later key column, added last so that older stores keep their order).
constexpr KeyColumn kRunKey[] = {
    {"run_id", ColumnType::kText, "TEXT PRIMARY KEY", "the run's id"},
    {"field_m", ColumnType::kReal, "REAL NOT NULL", "the field's side, in metres"},
    {"uavs", ColumnType::kInteger, "INTEGER NOT NULL", "UAVs in the run"},
    {"scenario", ColumnType::kInteger, "INTEGER NOT NULL", "the scenario's index in the grid"},
    {"scenario_seed", ColumnType::kText, "TEXT NOT NULL", "the seed its scenario was drawn from"},
    {"planner", ColumnType::kText, "TEXT NOT NULL", "the planner flown"}};
constexpr KeyColumn kRunCourse[] = {{"course", ColumnType::kText, "TEXT NOT NULL DEFAULT ''",
                                     "the course file's name; empty in a seeded grid", true}};
constexpr KeyColumn kUavKey[] = {
    {"run_id", ColumnType::kText, "TEXT NOT NULL", "the run's id"},
    {"uav_index", ColumnType::kInteger, "INTEGER NOT NULL", "the UAV's place in the scenario"}};

std::string columns_sql(std::span<const KeyColumn> keys) {
  std::string out;
  for (const auto& k : keys) out += std::string(", ") + k.name + " " + k.sql;
  return out;
}
template <class Row>
std::string columns_sql(std::span<const MetricColumn<Row>> columns) {
  std::string out;
  for (const auto& c : columns) {
    if (!c.stored) continue;
    out += ", ";
    out += c.name;
    out += " ";
    out += sql_type(c.type);
    if (!c.sql_constraint.empty()) {
      out += " ";
      out += c.sql_constraint;
    }
  }
  return out;
}

std::string schema_sql() {
  return "CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);\n"
         "CREATE TABLE IF NOT EXISTS runs(" +
         columns_sql(kRunKey).substr(2) + columns_sql(run_metric_columns()) +
         columns_sql(kRunCourse) +
         ");\n"
         "CREATE TABLE IF NOT EXISTS uavs(" +
         columns_sql(kUavKey).substr(2) + columns_sql(uav_metric_columns()) +
         ", PRIMARY KEY(run_id, uav_index));\n";
}

// A table's column names in the schema's order, "a, b, c". Every statement names them, so a
// column an older store was given later (ALTER TABLE appends it) is written and read by name.
void add_names(std::string& out, std::span<const KeyColumn> keys) {
  for (const auto& k : keys) out += std::string(out.empty() ? "" : ", ") + k.name;
}
template <class Row>
void add_names(std::string& out, std::span<const MetricColumn<Row>> columns) {
  for (const auto& c : columns) {
    if (c.stored) out += std::string(out.empty() ? "" : ", ") + std::string(c.name);
  }
}
std::string run_column_names() {
  std::string out;
  add_names(out, kRunKey);
  add_names(out, run_metric_columns());
  add_names(out, kRunCourse);
  return out;
}
std::string uav_column_names() {
  std::string out;
  add_names(out, kUavKey);
  add_names(out, uav_metric_columns());
  return out;
}

// "INSERT INTO table(a, b) VALUES(?, ?)" for the named columns.
std::string insert_sql(const char* table, const std::string& names) {
  std::string out = std::string("INSERT INTO ") + table + "(" + names + ") VALUES(?";
  for (const char c : names) {
    if (c == ',') out += ",?";
  }
  return out + ")";
}

// columns.json's description of a table: its columns in order, each with its name, unit, type,
// whether it is deterministic, whether it is part of the key, whether its CSV cell may be empty
// (null, or an empty text), and what it means.
nlohmann::json column_json(const char* name, ColumnType type, std::string_view unit,
                           bool deterministic, bool key, bool nullable,
                           std::string_view description) {
  return {{"name", name},
          {"unit", std::string(unit)},
          {"type", std::string(to_string(type))},
          {"deterministic", deterministic},
          {"key", key},
          {"nullable", nullable},
          {"description", std::string(description)}};
}
void add_keys(nlohmann::json& out, std::span<const KeyColumn> keys) {
  for (const auto& k : keys) {
    out.push_back(column_json(k.name, k.type, std::string_view(k.name) == "field_m" ? "m" : "",
                              true, true, k.may_be_empty, k.description));
  }
}
template <class Row>
void add_metrics(nlohmann::json& out, std::span<const MetricColumn<Row>> columns) {
  for (const auto& c : columns) {
    if (!c.stored) continue;
    out.push_back(column_json(std::string(c.name).c_str(), c.type, c.unit, c.deterministic, false,
                              c.nullable, c.description));
  }
}
std::string columns_json() {
  nlohmann::json runs = nlohmann::json::array();
  add_keys(runs, kRunKey);
  add_metrics(runs, run_metric_columns());
  add_keys(runs, kRunCourse);
  nlohmann::json uavs = nlohmann::json::array();
  add_keys(uavs, kUavKey);
  add_metrics(uavs, uav_metric_columns());
  return nlohmann::json{{"runs", runs}, {"uavs", uavs}}.dump(2) + "\n";
}

// A failed SQLite call: a write the disk or the file refused (full, read-only, an I/O error) is
// a WriteError; anything else (a malformed or foreign file) is the input's.
[[noreturn]] void fail(int rc, const std::string& what) {
  switch (rc & 0xff) {
    case SQLITE_FULL:
    case SQLITE_READONLY:
    case SQLITE_IOERR:
    case SQLITE_PERM:
      throw WriteError(what + " (could not be written)");
    default:
      throw InputError(what);
  }
}

// A prepared statement that finalises itself.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) {
      throw InputError(std::string("results store: ") + sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, const std::string& v) {
    sqlite3_bind_text(stmt_, i, v.c_str(), int(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int i, double v) {
    if (std::isfinite(v))
      sqlite3_bind_double(stmt_, i, v);
    else
      sqlite3_bind_null(stmt_, i);
    return *this;
  }
  Statement& bind(int i, std::int64_t v) {
    sqlite3_bind_int64(stmt_, i, v);
    return *this;
  }
  Statement& bind(int i, int v) { return bind(i, std::int64_t(v)); }
  Statement& bind(int i, bool v) { return bind(i, std::int64_t(v ? 1 : 0)); }
  Statement& bind(int i, const ColumnValue& v) {
    std::visit(
        [&](const auto& x) {
          if constexpr (std::is_same_v<std::decay_t<decltype(x)>, std::monostate>) {
            sqlite3_bind_null(stmt_, i);
          } else {
            bind(i, x);
          }
        },
        v);
    return *this;
  }
  // The stored metric columns of `row`, from parameter `first` on; the next parameter's index.
  template <class Row>
  int bind_columns(int first, std::span<const MetricColumn<Row>> columns, const Row& row) {
    for (const auto& c : columns) {
      if (c.stored) bind(first++, c.value(row));
    }
    return first;
  }
  Statement& bind(int i, const std::optional<double>& v) {
    if (v)
      sqlite3_bind_double(stmt_, i, *v);
    else
      sqlite3_bind_null(stmt_, i);
    return *this;
  }

  // Steps once; true while rows come.
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    const char* file = sqlite3_db_filename(db_, "main");
    fail(rc, std::string("results store '") + (file ? file : "") + "': " + sqlite3_errmsg(db_));
  }
  void run_and_reset() {
    step();
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  [[nodiscard]] int columns() const { return sqlite3_column_count(stmt_); }
  [[nodiscard]] std::optional<double> real(int i) const {
    if (sqlite3_column_type(stmt_, i) == SQLITE_NULL) return std::nullopt;
    return sqlite3_column_double(stmt_, i);
  }
  [[nodiscard]] std::string name(int i) const { return sqlite3_column_name(stmt_, i); }
  [[nodiscard]] std::string text(int i) const {
    const auto* t = sqlite3_column_text(stmt_, i);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  // A CSV cell: empty for NULL; reals in their shortest round-trip form.
  [[nodiscard]] std::string cell(int i) const {
    switch (sqlite3_column_type(stmt_, i)) {
      case SQLITE_NULL:
        return "";
      case SQLITE_INTEGER:
        return std::to_string(sqlite3_column_int64(stmt_, i));
      case SQLITE_FLOAT: {
        char buf[32];
        const auto r = std::to_chars(buf, buf + sizeof buf, sqlite3_column_double(stmt_, i));
        return std::string(buf, r.ptr);
      }
      default:
        return text(i);
    }
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

// The first setting that differs, as a path into the settings ("courses.a (... stored, ...
// now)"): objects are compared key by key, so one changed course is named, not the whole list.
std::string first_difference(const nlohmann::json& a, const nlohmann::json& b,
                             const std::string& path) {
  if (a.is_object() && b.is_object()) {
    const std::string prefix = path.empty() ? "" : path + ".";
    for (const auto& [k, v] : a.items()) {
      if (!b.contains(k)) return prefix + k + " (missing now)";
      if (b[k] != v) return first_difference(v, b[k], prefix + k);
    }
    for (const auto& [k, v] : b.items()) {
      if (!a.contains(k)) return prefix + k + " (new)";
    }
  }
  return (path.empty() ? "settings" : path) + " (" + a.dump() + " stored, " + b.dump() + " now)";
}

std::string first_difference(const std::string& a, const std::string& b) {
  return first_difference(nlohmann::json::parse(a, nullptr, false),
                          nlohmann::json::parse(b, nullptr, false), "");
}

}  // namespace

ResultsStore::ResultsStore(const fs::path& dir) : path_(dir / "results.sqlite") {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) {
    throw InputError("cannot use '" + dir.string() + "' as a results folder");
  }
  if (sqlite3_open(path_.c_str(), &db_) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError("cannot open '" + path_.string() + "': " + why);
  }
  sqlite3_busy_timeout(db_, 10000);
  try {
    exec("PRAGMA journal_mode=WAL;");
    exec("PRAGMA synchronous=NORMAL;");
    exec(schema_sql().c_str());
    // Stores from before velocity policies counted their own work hold, in nodes_expanded,
    // counts of other things for them: not added to, so that no column mixes the two. (Every
    // store older still is older than that, so the column migrations before it went with it.)
    if (!Statement(db_, "SELECT 1 FROM pragma_table_info('runs') WHERE name='policy_work'")
             .step()) {
      throw InputError("'" + path_.string() +
                       "' is a results store from before the policy_work column (its velocity "
                       "policies' nodes_expanded counts other things); use another folder");
    }
    add_pooled_deviation_ratio();
    Statement get(db_, "SELECT value FROM meta WHERE key='format'");
    if (get.step()) {
      if (get.text(0) != kFormat) {
        throw InputError("'" + path_.string() + "' is a results store of another format (" +
                         get.text(0) + ")");
      }
    } else {
      Statement put(db_, "INSERT INTO meta(key, value) VALUES('format', ?)");
      put.bind(1, std::string(kFormat)).run_and_reset();
    }
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

ResultsStore::~ResultsStore() { sqlite3_close(db_); }

void ResultsStore::add_pooled_deviation_ratio() {
  if (Statement(db_, "SELECT 1 FROM pragma_table_info('runs') WHERE name='deviation_ratio_pooled'")
          .step()) {
    return;
  }
  // A store from before the pooled ratio: it is worked out from the UAVs' rows, which hold each
  // UAV's ratio and straight length exactly, by the function the simulator uses, so that the
  // value is the one the run would have stored.
  exec("BEGIN IMMEDIATE;");
  try {
    exec("ALTER TABLE runs ADD COLUMN deviation_ratio_pooled REAL;");
    Statement uavs(db_,
                   "SELECT run_id, deviation_ratio, straight_length_m FROM uavs "
                   "ORDER BY run_id, uav_index");
    Statement put(db_, "UPDATE runs SET deviation_ratio_pooled = ? WHERE run_id = ?");
    std::string run;
    std::vector<UavOutcome> outcomes;
    const auto flush = [&] {
      if (!run.empty()) put.bind(1, pooled_deviation_ratio(outcomes)).bind(2, run).run_and_reset();
      outcomes.clear();
    };
    while (uavs.step()) {
      if (uavs.text(0) != run) {
        flush();
        run = uavs.text(0);
      }
      UavOutcome& o = outcomes.emplace_back();
      o.deviation_ratio = uavs.real(1);
      o.straight_length_m = uavs.real(2).value_or(0.0);
    }
    flush();
    exec("COMMIT;");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK;", nullptr, nullptr, nullptr);
    throw;
  }
}

void ResultsStore::exec(const char* sql) const {
  char* error = nullptr;
  if (const int rc = sqlite3_exec(db_, sql, nullptr, nullptr, &error); rc != SQLITE_OK) {
    const std::string why = error ? error : "unknown error";
    sqlite3_free(error);
    fail(rc, "results store '" + path_.string() + "': " + why);
  }
}

std::string ResultsStore::settings() const {
  Statement get(db_, "SELECT value FROM meta WHERE key='settings'");
  return get.step() ? get.text(0) : std::string();
}

void ResultsStore::bind_settings(const std::string& settings_json) {
  const std::string stored = settings();
  if (stored.empty()) {
    Statement put(db_, "INSERT INTO meta(key, value) VALUES('settings', ?)");
    put.bind(1, settings_json).run_and_reset();
    return;
  }
  if (stored != settings_json) {
    throw InputError("'" + path_.string() + "' holds runs made with other settings (" +
                     first_difference(stored, settings_json) +
                     "); use another --out folder, or the same settings");
  }
}

std::set<std::string> ResultsStore::finished_run_ids() const {
  std::set<std::string> ids;
  Statement q(db_, "SELECT run_id FROM runs");
  while (q.step()) ids.insert(q.text(0));
  return ids;
}

std::size_t ResultsStore::run_count() const {
  Statement q(db_, "SELECT COUNT(*) FROM runs");
  q.step();
  return std::size_t(std::stoull(q.cell(0)));
}

void ResultsStore::add(std::span<const RunRecord> records) {
  exec("BEGIN IMMEDIATE;");
  try {
    Statement run(db_, insert_sql("runs", run_column_names()).c_str());
    Statement uav(db_, insert_sql("uavs", uav_column_names()).c_str());
    for (const auto& r : records) {
      const RunMetrics& m = r.metrics;
      const std::string id = r.key.id();
      run.bind(1, id)
          .bind(2, r.key.field_m)
          .bind(3, r.key.uavs)
          .bind(4, r.key.scenario)
          .bind(5, std::to_string(r.scenario_seed))
          .bind(6, r.key.planner);
      run.bind(run.bind_columns(7, run_metric_columns(), m), r.key.course).run_and_reset();
      for (std::size_t i = 0; i < m.uavs.size(); ++i) {
        uav.bind(1, id).bind(2, std::int64_t(i));
        (void)uav.bind_columns(3, uav_metric_columns(), m.uavs[i]);
        uav.run_and_reset();
      }
    }
    exec("COMMIT;");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK;", nullptr, nullptr, nullptr);
    throw;
  }
}

std::optional<RunKey> ResultsStore::worst_run(const std::string& planner) const {
  Statement q(db_,
              "SELECT field_m, uavs, scenario, course FROM runs WHERE planner = ?1 AND "
              "field_m = (SELECT MIN(field_m) FROM runs WHERE planner = ?1) "
              "ORDER BY uavs DESC, crashed_uavs DESC, conflicts DESC, run_id LIMIT 1");
  q.bind(1, planner);
  if (!q.step()) return std::nullopt;
  return RunKey{std::stod(q.cell(0)), std::stoi(q.cell(1)), std::stoi(q.cell(2)), planner,
                q.text(3)};
}

std::vector<NotableRun> ResultsStore::notable_runs() const {
  std::vector<NotableRun> out;
  const auto pick = [&](const char* order, const char* why, const char* among) {
    // The first run of each configuration under `order` (ties: the smaller run id), of the runs
    // that are `among`.
    const std::string sql =
        std::string(
            "SELECT field_m, uavs, scenario, planner, course FROM (SELECT *, ROW_NUMBER() OVER ("
            "PARTITION BY field_m, uavs, planner ORDER BY ") +
        order + ", run_id) AS r FROM runs WHERE " + among + ") WHERE r = 1 ORDER BY run_id";
    Statement q(db_, sql.c_str());
    while (q.step()) {
      out.push_back(
          {{std::stod(q.cell(0)), std::stoi(q.cell(1)), std::stoi(q.cell(2)), q.text(3), q.text(4)},
           why});
    }
  };
  // A configuration in which no UAV crashed has no run of "most crashes".
  pick("crashed_uavs DESC, conflicts DESC", "most crashes", "crashed_uavs > 0");
  pick("deviation_ratio_max IS NULL, deviation_ratio_max DESC", "largest deviation", "1");
  std::sort(out.begin(), out.end(), [](const NotableRun& a, const NotableRun& b) {
    return a.key.id() != b.key.id() ? a.key.id() < b.key.id() : a.why < b.why;
  });
  return out;
}

void ResultsStore::merge_from(const ResultsStore& other) {
  const std::string theirs = other.settings();
  if (theirs.empty()) return;  // an empty store adds nothing
  bind_settings(theirs);
  {
    Statement attach(db_, "ATTACH DATABASE ? AS other");
    attach.bind(1, other.path_.string()).run_and_reset();
  }
  try {
    Statement dup(
        db_, "SELECT run_id FROM other.runs WHERE run_id IN (SELECT run_id FROM runs) LIMIT 1");
    if (dup.step()) {
      throw InputError("run " + dup.text(0) + " of '" + other.path_.string() + "' is already in '" +
                       path_.string() + "'");
    }
    exec("BEGIN IMMEDIATE;");
    try {
      const std::string runs = run_column_names(), uavs = uav_column_names();
      exec(("INSERT INTO runs(" + runs + ") SELECT " + runs +
            " FROM other.runs; INSERT INTO uavs(" + uavs + ") SELECT " + uavs + " FROM other.uavs;")
               .c_str());
      exec("COMMIT;");
    } catch (...) {
      sqlite3_exec(db_, "ROLLBACK;", nullptr, nullptr, nullptr);
      throw;
    }
  } catch (...) {
    sqlite3_exec(db_, "DETACH DATABASE other;", nullptr, nullptr, nullptr);
    throw;
  }
  exec("DETACH DATABASE other;");
}

void ResultsStore::export_csv(const fs::path& dir) const {
  const auto dump = [&](const char* sql, const fs::path& file) {
    Statement q(db_, sql);
    std::string out;
    for (int i = 0; i < q.columns(); ++i) out += (i ? "," : "") + q.name(i);
    out += "\n";
    while (q.step()) {
      for (int i = 0; i < q.columns(); ++i) {
        if (i) out += ',';
        out += q.cell(i);  // no cell holds a comma, quote or newline (ids are [a-z0-9-])
      }
      out += "\n";
    }
    write_file_atomically(file, out);
  };
  dump(("SELECT " + run_column_names() + " FROM runs ORDER BY run_id").c_str(), dir / "runs.csv");
  dump(("SELECT " + uav_column_names() + " FROM uavs ORDER BY run_id, uav_index").c_str(),
       dir / "uavs.csv");
  write_file_atomically(dir / "columns.json", columns_json());
}

}  // namespace uavca
