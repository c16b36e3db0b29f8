#!/usr/bin/env python3
"""tools/roomwise_sizing_report.py: the fleet-sizing table's intervals are scipy's Student-t
intervals over the seeds of each strategy and fleet size, the plot is written as SVG and PNG, and
a file that is not a sizing table is refused with exit code 2.
Usage: sizing_report_test.py <source dir>"""
import io
import math
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np
from scipy import stats

SOURCE = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "../../..")
sys.path.insert(0, os.path.join(SOURCE, "tools"))
import roomwise_sizing_report as sizing  # noqa: E402

HEADER = ("robots\tstrategy\tseed\tsubmitted\tcompleted\tthroughput_per_h\tcompletion_mean_min"
          "\tcompletion_p95_min\tfirst_attempt_success\n")


def write_table(path, rows):
    with open(path, "w", encoding="utf-8") as f:
        f.write(HEADER)
        for r in rows:
            f.write("\t".join(str(x) for x in r) + "\n")


def rows_of_fixture():
    rng = np.random.default_rng(3)
    rows = []
    for robots in (2, 4, 6):
        for seed in (1, 2, 3, 4):
            completed = int(40 * robots + rng.integers(0, 9))
            rows.append([robots, "aware", seed, 1000, completed, completed / 10.0,
                         round(90.0 / robots + rng.normal(0, 1), 3),
                         round(300.0 / robots + rng.normal(0, 3), 3), 0.8])
    rows.append([2, "blind", 1, 1000, 70, 7.0, 50.0, 160.0, 0.6])
    return rows


class SizingReport(unittest.TestCase):
    def test_intervals_are_scipys_and_one_seed_has_none(self):
        rows = rows_of_fixture()
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "sizing.tsv")
            write_table(path, rows)
            out = os.path.join(d, "report")
            self.assertEqual(sizing.main(["--sizing", path, "--out-dir", out]), 0)
            for ext in ("svg", "png"):
                self.assertGreater(os.path.getsize(os.path.join(out, f"sizing.{ext}")), 1000)
            with open(os.path.join(out, "sizing.md"), encoding="utf-8") as f:
                md = f.read()
        for robots in (2, 4, 6):
            v = np.array([r[6] for r in rows if r[0] == robots and r[1] == "aware"], dtype=float)
            lo, hi = stats.t.interval(0.95, len(v) - 1, loc=v.mean(), scale=stats.sem(v))
            expected = f"{v.mean():.1f} ± {(hi - lo) / 2:.1f}"
            line = next(l for l in md.splitlines() if l.startswith(f"| aware | {robots} | 4 |"))
            self.assertEqual([c.strip() for c in line.strip("|").split("|")][4], expected)
        blind = next(l for l in md.splitlines() if l.startswith("| blind | 2 | 1 |"))
        self.assertNotIn("±", blind)

    def test_refuses_a_file_that_is_not_a_sizing_table(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "timings.tsv")
            with open(path, "w", encoding="utf-8") as f:
                f.write("seed\tstrategy\tday\twall_s\n1\taware\t1\t3.2\n")
            r = subprocess.run([sys.executable, os.path.join(SOURCE, "tools/roomwise_sizing_report.py"),
                                "--sizing", path, "--out-dir", os.path.join(d, "out")],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 2)
            self.assertIn("not a sizing table", r.stderr)
            r = subprocess.run([sys.executable, os.path.join(SOURCE, "tools/roomwise_sizing_report.py"),
                                "--sizing", os.path.join(d, "missing.tsv"), "--out-dir", d],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 2)


if __name__ == "__main__":
    unittest.main()
