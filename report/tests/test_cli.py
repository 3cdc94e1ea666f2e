"""The command line through report/make_report.py, from another folder: exit statuses, --quiet, and
the files a report writes."""
import json
import os
import subprocess
import sys

from .support import FolderTest, run_row, uav_rows, write_study

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "make_report.py")


def report(*args):
    # the package must be found from the script's folder, whatever the current folder is
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True, cwd="/")


class CommandLine(FolderTest):
    def test_a_missing_folder_or_schema_exits_2_and_writes_nothing(self):
        r = report(os.path.join(self.tmp, "nothing"))
        self.assertEqual(r.returncode, 2)
        self.assertIn("no such directory", r.stderr)
        write_study(self.tmp, [run_row("r1", "none", 0)], uav_rows("r1"))
        os.unlink(os.path.join(self.tmp, "columns.json"))
        r = report(self.tmp)
        self.assertEqual(r.returncode, 2)
        self.assertIn("columns.json: no such file", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.tmp, "report.md")))

    def test_a_small_study_quietly(self):
        write_study(self.tmp, [run_row("r1", "none", 0), run_row("r2", "none", 1, conflicts=4)],
                    uav_rows("r1") + uav_rows("r2"), {"planners": ["none"], "scenarios": 2})
        r = report(self.tmp, "--quiet")
        self.assertEqual((r.returncode, r.stdout, r.stderr), (0, "", ""))
        with open(os.path.join(self.tmp, "report.md"), encoding="utf-8") as f:
            text = f.read()
        self.assertIn("## Configuration", text)
        self.assertIn("Fig. 4.10 (trajectories of one run) is not drawn: no trace JSON in `traces/` "
                      "(`uavca study --no-report` flies none; the same study command without "
                      "`--no-report` does).", text)
        self.assertTrue(os.path.isfile(os.path.join(self.tmp, "index.html")))
        self.assertTrue(os.path.isfile(os.path.join(self.tmp, "figures", "survival_rate.svg")))
        r = report(self.tmp)
        self.assertEqual(r.returncode, 0)
        self.assertIn("make_report: 7 figures (PNG and SVG)", r.stderr)

    def test_the_index_gives_the_headline_and_the_figures_before_the_replays(self):
        # issue 20, point 13: the numbers first, the long link table last
        write_study(self.tmp, [run_row("r1", "none", 0, uavs=4, crashed_uavs=2, survival_rate=0.5,
                                       conflicts=6),
                               run_row("r2", "none", 1, uavs=4, deviation_ratio_pooled=1.5),
                               run_row("r3", "none", 0, uavs=2)],
                    uav_rows("r1", 4, crashed=(0, 1)) + uav_rows("r2", 4) + uav_rows("r3"),
                    {"planners": ["none"], "uavs": [2, 4], "scenarios": 2})
        self.assertEqual(report(self.tmp, "--quiet").returncode, 0)
        with open(os.path.join(self.tmp, "index.html"), encoding="utf-8") as f:
            page = f.read()
        headline, figures, replays = (page.find(x) for x in ('id="headline"', "<h2>Figures", "<h2>Replays"))
        self.assertTrue(0 <= headline < figures < replays, (headline, figures, replays))
        # the 4-UAV configuration, by hand: survival (0.5 + 1) / 2, conflicts (6 + 0) / 2, crashed
        # UAVs (2 + 0) / 2, pooled deviation ratio (1 + 1.5) / 2, over 2 runs
        self.assertIn("<tr><td>500 m</td><td>4</td><td>none</td><td>2</td><td>0.750</td><td>3.0</td>"
                      "<td>1.00</td><td>1.250</td></tr>", page)

    def test_a_verdict_from_fewer_runs_than_the_thesis_says_so(self):
        # issue 20, point 4: 2 runs per configuration, where the thesis's plots rest on 100
        runs, uavs = [], []
        for k, (p, n, s) in enumerate((p, n, s) for p in ("none", "astar-conservative", "astar-aggressive")
                                      for n in (4, 16) for s in (0, 1)):
            runs.append(run_row(f"r{k}", p, s, uavs=n))
            uavs += uav_rows(f"r{k}", n)
        write_study(self.tmp, runs, uavs, {"planners": ["none", "astar-conservative", "astar-aggressive"],
                                           "uavs": [4, 16], "scenarios": 2})
        self.assertEqual(report(self.tmp, "--quiet").returncode, 0)
        with open(os.path.join(self.tmp, "report.md"), encoding="utf-8") as f:
            text = f.read()
        verdicts = [line for line in text.splitlines() if "**MATCHES**" in line or "**DIFFERS**" in line]
        self.assertTrue(verdicts)
        for line in verdicts:
            self.assertIn("from 2 runs per configuration, not the thesis's 100", line)
        self.assertIn(f"**{len(verdicts)} of the verdicts below rest on fewer runs per configuration than "
                      "the thesis's 100**", text)

    def test_a_trace_from_before_the_closest_approach(self):
        write_study(self.tmp, [run_row("r1", "none", 0)], uav_rows("r1"),
                    {"planners": ["none"], "trajectory_trace": "traces/r1.json"})
        os.makedirs(os.path.join(self.tmp, "traces"))
        uav = lambda i: {"id": f"u{i}", "start": [0, 10 * i], "waypoints": [[20, 10 * i]],  # noqa: E731
                         "samples": {"t": [0, 0.1], "x": [0, 0.5], "y": [10 * i, 10 * i],
                                     "phase": ["cruise", "done"]}}
        with open(os.path.join(self.tmp, "traces", "r1.json"), "w") as f:
            json.dump({"format": "uavca-trace", "version": 1, "planner": "none", "tick_s": 0.1,
                       "field": {"size_m": 500}, "uavs": [uav(0), uav(1)], "metrics": {}}, f)
        r = report(self.tmp, "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(self.tmp, "report.md"), encoding="utf-8") as f:
            text = f.read()
        self.assertIn("Note on Fig. 4.10: `traces/r1.json` is a trace of version 1, which does not say its "
                      "closest approach, so the figure does not mark it.", text)
        self.assertIn("(none, 2 UAVs): paths, starts, waypoints, 0 crash(es) (X)](figures/trajectories.png)", text)
        self.assertTrue(os.path.isfile(os.path.join(self.tmp, "figures", "trajectories.png")))
