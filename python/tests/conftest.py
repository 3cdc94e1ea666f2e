"""What every suite of the module shares: the command line it is checked against."""

import json
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def cli():
    """Runs `uavca ARGS...`; returns the CompletedProcess (text)."""
    binary = os.environ.get("UAVCA_BIN")
    if not binary:
        pytest.skip("UAVCA_BIN is not set (CTest sets it to the built uavca)")

    def run(*args, check=True):
        done = subprocess.run([binary, *map(str, args)], capture_output=True, text=True)
        if check and done.returncode != 0:
            raise AssertionError(f"uavca {' '.join(map(str, args))}: {done.returncode}\n"
                                 f"{done.stderr}")
        return done

    return run


# Wall-clock measurements: the only keys two runs of one configuration may differ in.
TIMINGS = {"plan_time_ms_max", "plan_time_ms_p50", "plan_time_ms_p99"}


def same_metrics(a, b):
    """The keys whose values differ, timings aside."""
    keys = (set(a) | set(b)) - TIMINGS
    return sorted(k for k in keys if a.get(k) != b.get(k))


def cli_metrics(cli, *args):
    return json.loads(cli("simulate", *args, "--json").stdout)
