"""data: the study folder is read by columns.json's types, and the schema's drift from what the
report reads is an InputError naming the file."""
import os

import numpy as np

from uavca_report.data import READS, InputError, Study, read_schema

from .support import FolderTest, run_row, schema, uav_rows, write_study


def small(d, **kw):
    """Two runs of `none`, 2 UAVs each, in a 500 m field."""
    write_study(d, [run_row("r1", "none", 0, conflicts=3), run_row("r2", "none", 1, conflicts=5)],
                uav_rows("r1") + uav_rows("r2"), **kw)


class ColumnsFile(FolderTest):
    def test_the_fixture_has_every_column_the_report_reads(self):
        names = {t: {c["name"] for c in schema()[t]} for t in ("runs", "uavs")}
        for table, reads in READS.items():
            for c in reads["text"] + reads["number"] + tuple(reads["optional"]):
                self.assertIn(c, names[table], f"{table}.{c}")

    def test_types_come_from_columns_json(self):
        # 1.5 conflicts: not an integer, as columns.json types `conflicts`; declared real, it is read
        write_study(self.tmp, [run_row("r1", "none", 0, conflicts=1.5)], uav_rows("r1"))
        with self.assertRaisesRegex(InputError, r"runs.csv line 2, column conflicts: '1.5' is not an integer"):
            Study(self.tmp)
        columns = schema()
        next(c for c in columns["runs"] if c["name"] == "conflicts")["type"] = "real"
        write_study(self.tmp, [run_row("r1", "none", 0, conflicts=1.5)], uav_rows("r1"), columns=columns)
        self.assertEqual(Study(self.tmp).col["conflicts"].tolist(), [1.5])

    def test_a_folder_without_columns_json_names_it(self):
        small(self.tmp)
        os.unlink(os.path.join(self.tmp, "columns.json"))
        with self.assertRaisesRegex(InputError, r"columns.json: no such file.*uavca report DIR"):
            Study(self.tmp)

    def test_a_column_the_report_reads_missing_from_the_schema(self):
        columns = schema()
        columns["runs"] = [c for c in columns["runs"] if c["name"] != "survival_rate"]
        small(self.tmp, columns=columns)
        with self.assertRaisesRegex(InputError, r"columns.json: `runs` lacks column\(s\) survival_rate, which the report reads"):
            Study(self.tmp)

    def test_a_column_of_another_type_than_the_report_reads(self):
        columns = schema()
        next(c for c in columns["uavs"] if c["name"] == "crashed")["type"] = "text"
        small(self.tmp, columns=columns)
        with self.assertRaisesRegex(InputError, r"`uavs`: crashed is str, not what the report reads"):
            Study(self.tmp)

    def test_an_unknown_type(self):
        columns = schema()
        columns["runs"][3]["type"] = "float"
        small(self.tmp, columns=columns)
        with self.assertRaisesRegex(InputError, r"runs\[3\] \(scenario\): type 'float' is not one of"):
            read_schema(self.tmp)

    def test_header_and_schema_must_name_the_same_columns(self):
        small(self.tmp)
        path = os.path.join(self.tmp, "runs.csv")
        with open(path) as f:
            text = f.read()
        with open(path, "w") as f:
            f.write(text.replace(",course\n", "\n", 1).replace(",\n", "\n"))
        with self.assertRaisesRegex(InputError, r"runs.csv: header lacks column\(s\) course"):
            Study(self.tmp)
        columns = schema()
        columns["runs"] = [c for c in columns["runs"] if c["name"] != "course"]
        small(self.tmp, columns=columns)
        with open(path, "w") as f:
            f.write(text)
        with self.assertRaisesRegex(InputError, r"runs.csv: column\(s\) course not in columns.json"):
            Study(self.tmp)


class Cells(FolderTest):
    def test_an_empty_metric_is_null_and_an_empty_text_is_empty(self):
        write_study(self.tmp, [run_row("r1", "none", 0, deviation_ratio_mean=None)], uav_rows("r1"))
        s = Study(self.tmp)      # the course column of a seeded run is empty, and may be
        self.assertTrue(np.isnan(s.col["deviation_ratio_mean"][0]))

    def test_a_key_or_a_flag_must_have_a_value(self):
        write_study(self.tmp, [run_row("r1", "none", None)], uav_rows("r1"))
        with self.assertRaisesRegex(InputError, r"runs.csv line 2, column scenario: empty"):
            Study(self.tmp)
        rows = uav_rows("r1")
        rows[1]["crashed"] = None
        write_study(self.tmp, [run_row("r1", "none", 0)], rows)
        with self.assertRaisesRegex(InputError, r"uavs.csv line 3, column crashed: empty"):
            Study(self.tmp)

    def test_columns_json_may_say_nullable(self):
        columns = schema()
        next(c for c in columns["runs"] if c["name"] == "conflicts")["nullable"] = False
        write_study(self.tmp, [run_row("r1", "none", 0, conflicts=None)], uav_rows("r1"), columns=columns)
        with self.assertRaisesRegex(InputError, r"column conflicts: empty"):
            Study(self.tmp)

    def test_a_run_needs_an_id_and_a_planner(self):
        write_study(self.tmp, [run_row("r1", "", 0)], uav_rows("r1"))
        with self.assertRaisesRegex(InputError, r"runs.csv line 2: no planner"):
            Study(self.tmp)


class Cooperation(FolderTest):
    def test_a_schema_without_cooperative_is_an_older_study_where_all_cooperated(self):
        columns = schema()
        columns["uavs"] = [c for c in columns["uavs"] if c["name"] != "cooperative"]
        small(self.tmp, columns=columns)
        s = Study(self.tmp)
        self.assertFalse(s.has_coop_column)
        self.assertEqual(s.n_noncoop, 0)
        self.assertEqual(s.uav_coop.tolist(), [1.0] * 4)

    def test_non_cooperative_rows_are_counted(self):
        rows = uav_rows("r1") + uav_rows("r2")
        rows[1]["cooperative"] = 0
        write_study(self.tmp, [run_row("r1", "none", 0), run_row("r2", "none", 1)], rows)
        s = Study(self.tmp)
        self.assertTrue(s.has_coop_column)
        self.assertEqual(s.n_noncoop, 1)


class PlannerKeys(FolderTest):
    """The A* keys are `astar.*`; a study written when they were bare reads the same."""

    def settings(self, planner_params):
        return {"planners": ["astar-conservative"], "planner_params": planner_params}

    def test_bare_and_prefixed_keys_read_alike(self):
        from uavca_report.formatting import astar_form
        forms = []
        for pp in ({"motion": "flyable", "danger_model": "swept"},
                   {"astar.motion": "flyable", "astar.danger_model": "swept"}):
            write_study(self.tmp, [run_row("r1", "astar-conservative", 0)], uav_rows("r1"),
                        settings=self.settings({**pp, "dijkstra.motion": "grid"}))
            s = Study(self.tmp)
            self.assertEqual(s.settings["planner_params"],
                             {"astar.motion": "flyable", "astar.danger_model": "swept", "dijkstra.motion": "grid"})
            forms.append(astar_form(s))
        self.assertEqual(forms[0], forms[1])
        self.assertTrue(forms[0].startswith("swept, flyable"), forms[0])

    def test_planner_params_must_be_an_object(self):
        write_study(self.tmp, [run_row("r1", "none", 0)], uav_rows("r1"), settings={"planner_params": [1]})
        with self.assertRaisesRegex(InputError, r"`planner_params` must be an object"):
            Study(self.tmp)
