"""trajectories: the closest approach is the trace's own (format version 2), and the trace drawn is
the one study.json names."""
import json
import os

from uavca_report.trajectories import choose_trace, closest_approach, says_closest_approach

from .support import FolderTest


class StudyStub:
    def __init__(self, d, settings):
        self.dir, self.settings = d, settings


class ClosestApproach(FolderTest):
    def test_read_from_the_trace(self):
        trace = {"version": 2, "closest_approach": {"uav_a": "u2", "uav_b": "u4", "time_s": 41.2,
                                                    "distance_m": 3.91, "position_m": [10.5, 20.25]}}
        self.assertEqual(closest_approach(trace), (3.91, 41.2, "u2", "u4", (10.5, 20.25)))
        self.assertTrue(says_closest_approach(trace))

    def test_none_shared_a_tick_or_an_older_trace(self):
        self.assertIsNone(closest_approach({"version": 2, "closest_approach": None}))
        self.assertTrue(says_closest_approach({"version": 2, "closest_approach": None}))
        self.assertIsNone(closest_approach({"version": 1}))
        self.assertFalse(says_closest_approach({"version": 1}))

    def test_malformed(self):
        with self.assertRaises(ValueError):
            closest_approach({"closest_approach": [1, 2]})
        with self.assertRaises(KeyError):
            closest_approach({"closest_approach": {"uav_a": "u0"}})


class ChooseTrace(FolderTest):
    def write(self, name):
        os.makedirs(os.path.join(self.tmp, "traces"), exist_ok=True)
        with open(os.path.join(self.tmp, "traces", name), "w") as f:
            json.dump({}, f)

    def test_the_trace_study_json_names(self):
        self.write("a.json")
        self.write("worst.json")
        path, note = choose_trace(StudyStub(self.tmp, {"trajectory_trace": "traces/worst.json"}))
        self.assertEqual((os.path.basename(path), note), ("worst.json", ""))
        path, note = choose_trace(StudyStub(self.tmp, {"trajectory_trace": "worst.json"}))
        self.assertEqual(os.path.basename(path), "worst.json")

    def test_else_the_first_with_a_note(self):
        self.write("b.json")
        self.write("a.json")
        path, note = choose_trace(StudyStub(self.tmp, {"trajectory_trace": "gone.json"}))
        self.assertEqual(os.path.basename(path), "a.json")
        self.assertIn("`gone.json`, which does not exist; using the first trace found instead.", note)
        path, note = choose_trace(StudyStub(os.path.join(self.tmp, "none"), {}))
        self.assertIsNone(path)
        self.assertTrue(note.startswith("no trace JSON in `traces/` (`uavca study --no-report`"), note)
