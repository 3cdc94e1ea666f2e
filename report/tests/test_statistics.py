"""statistics: nearest-rank quantiles from a table, and the bootstrap's fixed-seed intervals."""
import math
import unittest

import numpy as np

from uavca_report.statistics import bootstrap_diff_ci, bootstrap_mean_ci, mean, nearest_rank, share_stats


class NearestRank(unittest.TestCase):
    def test_table(self):
        # the least v with P(X <= v) >= q over 1..10, as read off the CDF's steps
        x = [7, 3, 10, 1, 5, 9, 2, 8, 4, 6]
        for q, want in ((0.0, 1), (0.1, 1), (0.11, 2), (0.5, 5), (0.95, 10), (0.99, 10), (1.0, 10)):
            self.assertEqual(nearest_rank(x, q), want, q)
        # 100 runs: the 99th percentile is the second largest, so one outlier does not set it
        self.assertEqual(nearest_rank(list(range(1, 101)), 0.99), 99)
        self.assertTrue(math.isnan(nearest_rank([], 0.5)))


class Bootstrap(unittest.TestCase):
    def test_degenerate_samples(self):
        self.assertEqual(bootstrap_mean_ci([2.5, 2.5, 2.5], "k"), (2.5, 2.5))
        self.assertEqual(bootstrap_mean_ci([4.0], "k"), (4.0, 4.0))
        self.assertTrue(all(math.isnan(v) for v in bootstrap_mean_ci([], "k")))
        self.assertTrue(all(math.isnan(v) for v in bootstrap_diff_ci([], [1.0], "k")))
        self.assertTrue(math.isnan(mean([])))

    def test_seeded_by_its_key(self):
        x = [0, 0, 1, 3, 7, 2, 2, 9, 1, 0]
        a = bootstrap_mean_ci(x, "conflicts|500.0|4|none")
        self.assertEqual(a, bootstrap_mean_ci(list(x), "conflicts|500.0|4|none"))
        self.assertNotEqual(a, bootstrap_mean_ci(x, "conflicts|500.0|8|none"))
        lo, hi = a
        self.assertLess(lo, np.mean(x))
        self.assertGreater(hi, np.mean(x))
        self.assertGreaterEqual(lo, 0.0)
        self.assertLessEqual(hi, 9.0)

    def test_shares_of_two_runs(self):
        # class a: run 1 keeps 2 of 2, run 2 keeps 1 of 2; class b: 0 of 2, then 1 of 2. Drawn with
        # replacement the two runs give (1, 1), (2, 2) or one of each: shares 1, 1/2 and 3/4 for a,
        # 0, 1/2 and 1/4 for b, and differences 1, 0 and 1/2
        (a, b), diff = share_stats([([2, 2], [2, 1]), ([2, 2], [0, 1])], "hand")
        self.assertEqual(a, (4, 0.75, 0.5, 1.0))
        self.assertEqual(b, (4, 0.25, 0.0, 0.5))
        self.assertEqual(diff, (2, 0.5, 0.0, 1.0))
