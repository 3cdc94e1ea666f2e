"""The report's statistics: percentile-bootstrap intervals, shares of UAVs resampled by run, and
nearest-rank quantiles. Every random draw is seeded from a fixed seed and a key naming what is
drawn, so that the report is the same on every run and one number does not move when another
is added."""
import math
import zlib

import numpy as np

BOOT_RESAMPLES = 2000
BOOT_SEED = 20240501          # fixed: the report is the same on every run
CI_LEVEL = 0.95


def rng_for(key):
    return np.random.default_rng([BOOT_SEED, zlib.crc32(key.encode())])


def bootstrap_mean_ci(x, key):
    """Percentile bootstrap interval of the mean; the RNG is seeded from a fixed seed and key."""
    x = np.asarray(x, dtype=float)
    n = len(x)
    if n == 0:
        return (math.nan, math.nan)
    if n == 1 or np.all(x == x[0]):
        return (float(x[0]), float(x[0]))
    idx = rng_for(key).integers(0, n, size=(BOOT_RESAMPLES, n))
    means = x[idx].mean(axis=1)
    a = (1 - CI_LEVEL) / 2 * 100
    lo, hi = np.percentile(means, [a, 100 - a])
    return (float(lo), float(hi))


def bootstrap_diff_ci(a, b, key):
    """Percentile bootstrap interval of mean(a) - mean(b), a and b resampled independently."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if len(a) == 0 or len(b) == 0:
        return (math.nan, math.nan)
    rng = rng_for(key)
    da = a[rng.integers(0, len(a), size=(BOOT_RESAMPLES, len(a)))].mean(axis=1)
    db = b[rng.integers(0, len(b), size=(BOOT_RESAMPLES, len(b)))].mean(axis=1)
    q = (1 - CI_LEVEL) / 2 * 100
    lo, hi = np.percentile(da - db, [q, 100 - q])
    return (float(lo), float(hi))


def share_stats(groups, key):
    """Shares of UAVs not crashed over a configuration's runs, resampled by run.

    `groups` is [(uavs, survivors), ...], one pair of per-run arrays per class of UAV. Returns, per
    class, (UAVs, share = survivors / UAVs over all the runs, lo, hi), and for the first class
    minus the second (runs, difference of the shares, lo, hi) over the runs that have UAVs of both.
    The intervals are percentile bootstraps: the runs (not the UAVs, which share a run's traffic)
    are drawn with replacement, the RNG seeded from a fixed seed and key as everywhere else."""
    out = []
    for c, s in groups:
        c, s = np.asarray(c, dtype=float), np.asarray(s, dtype=float)
        keep = c > 0
        c, s = c[keep], s[keep]
        if len(c) == 0:
            out.append((0, math.nan, math.nan, math.nan))
            continue
        share = float(s.sum() / c.sum())
        if len(c) == 1 or np.all(s * c[0] == s[0] * c):
            out.append((int(c.sum()), share, share, share))
            continue
        idx = rng_for(key + f"|{len(out)}").integers(0, len(c), size=(BOOT_RESAMPLES, len(c)))
        q = (1 - CI_LEVEL) / 2 * 100
        lo, hi = np.percentile(s[idx].sum(axis=1) / c[idx].sum(axis=1), [q, 100 - q])
        out.append((int(c.sum()), share, float(lo), float(hi)))
    (ca, sa), (cb, sb) = [(np.asarray(c, dtype=float), np.asarray(s, dtype=float)) for c, s in groups[:2]]
    both = (ca > 0) & (cb > 0)
    ca, sa, cb, sb = ca[both], sa[both], cb[both], sb[both]
    if not both.any():
        return out, (0, math.nan, math.nan, math.nan)
    d = float(sa.sum() / ca.sum() - sb.sum() / cb.sum())
    if len(ca) == 1:
        return out, (1, d, d, d)
    idx = rng_for(key + "|diff").integers(0, len(ca), size=(BOOT_RESAMPLES, len(ca)))
    dd = sa[idx].sum(axis=1) / ca[idx].sum(axis=1) - sb[idx].sum(axis=1) / cb[idx].sum(axis=1)
    q = (1 - CI_LEVEL) / 2 * 100
    lo, hi = np.percentile(dd, [q, 100 - q])
    if np.all(dd == dd[0]):
        lo = hi = d
    return out, (int(both.sum()), d, float(lo), float(hi))


def nearest_rank(x, q):
    """Nearest-rank quantile: the least value v with P(X <= v) >= q (as read off a CDF)."""
    x = np.sort(np.asarray(x, dtype=float))
    if len(x) == 0:
        return math.nan
    k = max(1, int(math.ceil(q * len(x) - 1e-9)))
    return float(x[min(k, len(x)) - 1])


def mean(x):
    return float(np.mean(x)) if len(x) else math.nan
