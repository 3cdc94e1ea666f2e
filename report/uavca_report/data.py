"""A study folder as the report reads it: columns.json (the tables' schema, written by the C++
results store beside the CSVs), runs.csv and uavs.csv read by its types, and study.json.

columns.json names each table's columns in order, with its type (integer, real, text or bool)
and whether it is part of the key. The report takes the types from there and spells no column's
type itself: it names only the columns it reads. A cell may be empty (null) only where
columns.json says `"nullable": true` (a file without the word: unless its column is a key of a
number type or a bool); a text cell is never null, since a CSV cannot tell an empty text from
none (a seeded run's `course` is empty)."""
import csv
import json
import math
import os

import numpy as np

from .planners import BASELINE

COLUMNS_FILE = "columns.json"
TYPES = {"integer": "int", "real": "float", "text": "str", "bool": "bool"}   # columns.json -> parser
NUMBER_TYPES = ("integer", "real", "bool")

# the columns the report reads, by table: those it must find (text or number), and those an
# older schema may lack, with the value every row then takes
READS = {
    "runs": {"text": ("run_id", "planner", "crash_rule"),
             "number": ("field_m", "uavs", "scenario", "crashed_uavs", "conflicts", "survival_rate",
                        "deviation_ratio_mean", "deviation_ratio_max", "planner_calls",
                        "plan_time_ms_p50", "plan_time_ms_p99", "plan_time_ms_max"),
             # a study from before the pooled ratio: its runs have none (the results store
             # gives one to its runs when it is opened again)
             "optional": {"deviation_ratio_pooled": None}},
    "uavs": {"text": ("run_id",),
             "number": ("uav_index", "crashed", "deviation_ratio"),
             # 0: flies its mission, never avoids, shares no intent; a study from before
             # non-cooperative UAVs has no such column, and every UAV cooperated
             "optional": {"cooperative": 1.0}},
}


class InputError(Exception):
    """Missing or malformed input: exit status 2."""


class Column:
    """One column of a table as columns.json describes it."""

    def __init__(self, name, kind, nullable):
        self.name, self.kind, self.nullable = name, kind, nullable


def read_json_object(path):
    """The JSON object in `path`; InputError naming the file when it is not one."""
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    except (OSError, ValueError) as e:
        raise InputError(f"{path}: not valid JSON ({e})") from None
    if not isinstance(doc, dict):
        raise InputError(f"{path}: the top level must be an object")
    return doc


def read_schema(d):
    """{table: [Column, ...]} from DIR/columns.json, for the tables `runs` and `uavs`."""
    path = os.path.join(d, COLUMNS_FILE)
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file. It gives the columns of runs.csv and uavs.csv; "
                         "`uavca study`, `uavca merge` and `uavca report DIR` (from DIR/results.sqlite) "
                         "write it")
    doc = read_json_object(path)
    schema = {}
    for table in READS:
        entries = doc.get(table)
        if not isinstance(entries, list) or not entries:
            raise InputError(f"{path}: `{table}` must be a list of columns")
        cols, seen = [], set()
        for i, e in enumerate(entries):
            where = f"{path}: {table}[{i}]"
            if not isinstance(e, dict) or not isinstance(e.get("name"), str) or not e["name"]:
                raise InputError(f"{where}: a column needs a `name`")
            if e.get("type") not in TYPES:
                raise InputError(f"{where} ({e['name']}): type {e.get('type')!r} is not one of "
                                 + ", ".join(TYPES))
            if e["name"] in seen:
                raise InputError(f"{where}: column {e['name']} is listed twice")
            seen.add(e["name"])
            nullable = e.get("nullable")
            if not isinstance(nullable, bool):
                nullable = e["type"] == "text" or not (e["type"] == "bool" or (e.get("key") is True))
            cols.append(Column(e["name"], TYPES[e["type"]], nullable))
        kinds = {c.name: c.kind for c in cols}
        reads = READS[table]
        missing = [c for c in reads["text"] + reads["number"] if c not in kinds]
        if missing:
            raise InputError(f"{path}: `{table}` lacks column(s) {', '.join(missing)}, which the report reads")
        wrong = [f"{c} is {kinds[c]}" for c in reads["number"] if kinds[c] == "str"]
        wrong += [f"{c} is not text" for c in reads["text"] if kinds[c] != "str"]
        wrong += [f"{c} is text" for c in reads["optional"] if kinds.get(c) == "str"]
        if wrong:
            raise InputError(f"{path}: `{table}`: {'; '.join(wrong)}, not what the report reads")
        schema[table] = cols
    return schema


def parse_value(text, kind, nullable, where):
    text = text.strip()
    if kind == "str":
        return text
    if text == "":
        if not nullable:
            raise InputError(f"{where}: empty, but this column must have a value")
        return None
    if kind == "bool":
        low = text.lower()
        if low in ("1", "true"):
            return 1.0
        if low in ("0", "false"):
            return 0.0
        raise InputError(f"{where}: {text!r} is not 0 or 1")
    try:
        v = float(text)
    except ValueError:
        raise InputError(f"{where}: {text!r} is not a number") from None
    if kind == "int":
        if not math.isfinite(v) or v != int(v):
            raise InputError(f"{where}: {text!r} is not an integer")
        return int(v)
    if math.isnan(v):
        return None
    return v


def read_table(path, columns, optional):
    """Read a CSV into {column: list} by `columns` (columns.json's, in its order): the header must
    name exactly those columns. A column of `optional` ({name: value}) that the schema lacks is
    filled with its value in every row."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file")
    name = os.path.basename(path)
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            try:
                header = next(reader)
            except StopIteration:
                raise InputError(f"{path}: empty file (no header row)") from None
            header = [h.strip() for h in header]
            pos = {h: i for i, h in enumerate(header)}
            missing = [c.name for c in columns if c.name not in pos]
            if missing:
                raise InputError(f"{path}: header lacks column(s) {', '.join(missing)}")
            listed = {c.name for c in columns}
            extra = [h for h in header if h not in listed]
            if extra:
                raise InputError(f"{path}: column(s) {', '.join(extra)} not in {COLUMNS_FILE}")
            out = {c.name: [] for c in columns}
            spec = [(c.name, c.kind, c.nullable, pos[c.name]) for c in columns]
            width = len(header)
            for lineno, row in enumerate(reader, start=2):
                if not row or (len(row) == 1 and row[0].strip() == ""):
                    continue
                if len(row) != width:
                    raise InputError(f"{name} line {lineno}: {len(row)} fields, the header has {width}")
                for c, k, n, i in spec:
                    out[c].append(parse_value(row[i], k, n, f"{name} line {lineno}, column {c}"))
    except UnicodeDecodeError as e:
        raise InputError(f"{path}: not UTF-8 text ({e})") from None
    except csv.Error as e:
        raise InputError(f"{path}: not valid CSV ({e})") from None
    rows = len(out[columns[0].name])
    for c, value in optional.items():
        if c not in out:
            out[c] = [value] * rows
    return out


def to_float_array(values):
    return np.array([np.nan if v is None else float(v) for v in values], dtype=float)


def planner_key(key):
    """A planner parameter's key by the name uavca records it under: every planner's keys are
    prefixed with its name, and a bare key is one of the A* keys that earlier versions wrote bare
    (`motion` for `astar.motion`), which uavca still takes as an alias."""
    return key if "." in key else "astar." + key


class Study:
    """The runs, the UAV rows and the study's settings, with groupings for the figures."""

    def __init__(self, d):
        self.dir = d
        self.warnings = []
        schema = read_schema(d)
        runs = read_table(os.path.join(d, "runs.csv"), schema["runs"], READS["runs"]["optional"])
        if not runs["run_id"]:
            raise InputError(os.path.join(d, "runs.csv") + ": no runs (only a header)")
        for c in ("run_id", "planner"):      # they name the run and what flew it
            empty = next((i for i, v in enumerate(runs[c]) if v == ""), None)
            if empty is not None:
                raise InputError(f"runs.csv line {empty + 2}: no {c}")
        uavs = read_table(os.path.join(d, "uavs.csv"), schema["uavs"], READS["uavs"]["optional"])
        # a study from before non-cooperative UAVs has no `cooperative`: all cooperated
        self.has_coop_column = any(c.name == "cooperative" for c in schema["uavs"])
        self.n_runs = len(runs["run_id"])
        self.n_uav_rows = len(uavs["run_id"])

        seen = {}
        for i, r in enumerate(runs["run_id"]):
            if r in seen:
                raise InputError(f"runs.csv: run_id {r} appears twice (lines {seen[r] + 2} and {i + 2})")
            seen[r] = i
        self.run_index = seen

        self.settings = self._read_settings(d)

        self.planner_of = runs["planner"]
        self.field = to_float_array(runs["field_m"])
        self.nuav = np.array(runs["uavs"], dtype=int)
        self.scenario = np.array(runs["scenario"], dtype=int)
        self.crash_rules = sorted(set(r for r in runs["crash_rule"] if r))
        self.col = {c.name: to_float_array(runs[c.name]) for c in schema["runs"] if c.kind != "str"}
        self.col["uavs"] = self.nuav.astype(float)
        if (self.nuav < 1).any():
            raise InputError("runs.csv: a run has fewer than 1 UAV")
        if not np.isfinite(self.field).all() or (self.field <= 0).any():
            raise InputError("runs.csv: field_m must be a positive number")

        # survivors in each run (for the worst-run claim)
        self.col["survivors"] = self.nuav - self.col["crashed_uavs"]

        self.fields = sorted(set(self.field.tolist()))
        self.counts = sorted(set(self.nuav.tolist()))
        in_data = set(self.planner_of)
        order = []
        if BASELINE in in_data:
            order.append(BASELINE)
        for p in self.settings.get("planners") or []:
            if isinstance(p, str) and p in in_data and p not in order:
                order.append(p)
        order += sorted(in_data - set(order))
        self.planners = order
        if BASELINE not in in_data:
            self.warnings.append("The runs hold no baseline (`none`) runs, so no result can be "
                                 "judged against flying straight (SPEC 6 asks for them).")

        # groups: (field, uavs, planner) -> run indices, in input order
        groups = {}
        for i in range(self.n_runs):
            groups.setdefault((self.field[i], int(self.nuav[i]), self.planner_of[i]), []).append(i)
        self.groups = {k: np.array(v, dtype=int) for k, v in groups.items()}
        dup = 0
        for k, idx in self.groups.items():
            dup += len(idx) - len(set(self.scenario[idx].tolist()))
        if dup:
            self.warnings.append(f"{dup} run(s) repeat a (field, UAVs, planner, scenario) "
                                 "configuration that another run already has; all are counted.")

        # UAV rows
        self.uav_run = [self.run_index.get(r, -1) for r in uavs["run_id"]]
        orphan = sum(1 for i in self.uav_run if i < 0)
        if orphan:
            self.warnings.append(f"{orphan} row(s) of uavs.csv name a run_id that runs.csv lacks; they are ignored.")
        self.uav_run = np.array(self.uav_run, dtype=int)
        self.uav_dev = to_float_array(uavs["deviation_ratio"])
        per_run = np.bincount(self.uav_run[self.uav_run >= 0], minlength=self.n_runs)
        bad = int((per_run != self.nuav).sum())
        if bad:
            self.warnings.append(f"{bad} run(s) have a number of rows in uavs.csv different from their `uavs` column.")
        crashed_rows = np.bincount(self.uav_run[self.uav_run >= 0],
                                   weights=to_float_array(uavs["crashed"])[self.uav_run >= 0],
                                   minlength=self.n_runs)
        self.uav_crashed = to_float_array(uavs["crashed"])
        self.uav_coop = to_float_array(uavs["cooperative"])
        ok = self.uav_run >= 0
        self.n_noncoop = int((self.uav_coop[ok] == 0).sum())
        # per run: UAVs and survivors among the cooperative and the non-cooperative UAVs
        self.coop_counts = {}
        for label, cls in (("coop", 1.0), ("noncoop", 0.0)):
            m = ok & (self.uav_coop == cls)
            self.coop_counts[label] = (
                np.bincount(self.uav_run[m], minlength=self.n_runs).astype(float),
                np.bincount(self.uav_run[m], weights=1.0 - self.uav_crashed[m], minlength=self.n_runs))
        known = np.isfinite(self.col["crashed_uavs"]) & (per_run == self.nuav)
        mism = int((crashed_rows[known] != self.col["crashed_uavs"][known]).sum())
        if mism:
            self.warnings.append(f"{mism} run(s): crashed_uavs differs from the number of crashed rows in uavs.csv.")

        # scenarios expected from the settings
        # only for the configurations of study.json's grid: runs of another grid in the same
        # folder are complete or not by their own grid, which no file records
        exp = self.settings.get("scenarios")
        grid_planners = set(self.settings.get("planners") or [])
        grid_counts = {int(n) for n in (self.settings.get("uavs") or []) if isinstance(n, (int, float))}
        grid_fields = {float(f) for f in (self.settings.get("fields") or []) if isinstance(f, (int, float))}
        if isinstance(exp, int):
            short = [(k, len(v)) for k, v in self.groups.items()
                     if len(v) < exp and k[0] in grid_fields and k[1] in grid_counts and k[2] in grid_planners]
            if short:
                self.warnings.append(f"{len(short)} configuration(s) of the study's grid have fewer runs than "
                                     f"its {exp} scenarios: the study is unfinished (the same study command "
                                     "resumes it); their statistics use the runs present.")
            others = [k for k in self.groups
                      if not (k[0] in grid_fields and k[1] in grid_counts and k[2] in grid_planners)]
            if others and (grid_planners or grid_counts or grid_fields):
                self.warnings.append(f"{len(others)} configuration(s) are outside the grid of study.json (the "
                                     "last study command's): the folder holds runs of more than one grid, and "
                                     "the report tables them all.")

    def _read_settings(self, d):
        path = os.path.join(d, "study.json")
        if not os.path.exists(path):
            self.warnings.append("study.json is missing: the configuration below is inferred from the runs.")
            return {}
        s = read_json_object(path)
        for key in ("planners", "uavs", "fields"):
            if key in s and not isinstance(s[key], list):
                raise InputError(f"{path}: `{key}` must be a list")
        for key in ("overrides", "params", "planner_params"):
            if key in s and not isinstance(s[key], dict):
                raise InputError(f"{path}: `{key}` must be an object")
        if "planner_params" in s:
            s["planner_params"] = {planner_key(k): v for k, v in s["planner_params"].items()}
        return s

    # ---- selections

    def runs(self, field, uavs, planner):
        return self.groups.get((float(field), int(uavs), planner), np.zeros(0, dtype=int))

    def values(self, metric, field, uavs, planner, drop_nan=True):
        idx = self.runs(field, uavs, planner)
        v = self.col[metric][idx]
        return v[np.isfinite(v)] if drop_nan else v

    def paired(self, metric, field, uavs, pa, pb):
        """Values of two planners on the scenarios both ran (and both have a value for)."""
        ia, ib = self.runs(field, uavs, pa), self.runs(field, uavs, pb)
        ma = {int(self.scenario[i]): self.col[metric][i] for i in ia}
        mb = {int(self.scenario[i]): self.col[metric][i] for i in ib}
        common = sorted(s for s in set(ma) & set(mb) if np.isfinite(ma[s]) and np.isfinite(mb[s]))
        return np.array([ma[s] for s in common]), np.array([mb[s] for s in common])

    def uav_deviation(self, field, uavs, planner):
        idx = set(self.runs(field, uavs, planner).tolist())
        if not idx:
            return np.zeros(0)
        mask = np.isin(self.uav_run, np.array(sorted(idx)))
        v = self.uav_dev[mask]
        return v[np.isfinite(v)]
