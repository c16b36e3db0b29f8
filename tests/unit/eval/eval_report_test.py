#!/usr/bin/env python3
"""tools/roomwise_eval_report.py: its intervals are scipy's Student-t intervals (not a typed-in
table), its tables read the results documents roomwise-eval-metrics collect writes, and it draws
every plot as SVG and PNG. Fixture: tests/data/eval_report (three seeds each of two strategies,
results documents in the collect format, and a timings.tsv that leaves one run out).
Usage: eval_report_test.py <source dir>"""
import glob
import json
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
import roomwise_eval_report as report  # noqa: E402

FIXTURE = os.path.join(SOURCE, "tests/data/eval_report")


def scipy_interval(values):
    """Mean and half-width of the 95 % interval as scipy computes it."""
    v = np.asarray(values, dtype=float)
    lo, hi = stats.t.interval(0.95, len(v) - 1, loc=v.mean(), scale=stats.sem(v))
    return v.mean(), (hi - lo) / 2


def interval_text(values, digits):
    """The report's "mean ± half" for values; scipy's interval, or ± 0 when they are all equal
    (scipy answers NaN for a zero standard error)."""
    v = np.asarray(values, dtype=float)
    if np.all(v == v[0]):
        return f"{v[0]:.{digits}f} ± {0:.{digits}f}"
    mean, half = scipy_interval(v)
    return f"{mean:.{digits}f} ± {half:.{digits}f}"


def runs_of(strategy):
    out = []
    for path in sorted(glob.glob(os.path.join(FIXTURE, "results", f"{strategy}-s*.json"))):
        with open(path, encoding="utf-8") as f:
            out.append(json.load(f))
    return out


def table_rows(md, header_start):
    """The rows of the Markdown table whose header starts with `header_start`, as cell lists."""
    lines = md.splitlines()
    start = next(i for i, l in enumerate(lines) if l.startswith(header_start))
    rows = []
    for line in lines[start + 2:]:
        if not line.startswith("|"):
            break
        rows.append([c.strip() for c in line.strip("|").split("|")])
    return rows


class Intervals(unittest.TestCase):
    def test_half_width_is_scipys_for_every_sample_size(self):
        rng = np.random.default_rng(7)
        for n in list(range(2, 41)) + [100]:
            v = rng.normal(10, 3, n)
            mean, half = scipy_interval(v)
            s = report.stat_of(list(v))
            self.assertEqual(s.n, n)
            self.assertAlmostEqual(s.mean, mean, places=12)
            self.assertAlmostEqual(s.half, half, places=12, msg=f"n = {n}")

    def test_beyond_thirty_runs_is_not_the_normal_quantile(self):
        # The typed-in table used 1.96 from 31 degrees of freedom on; t(0.975, 31) = 2.0395.
        self.assertAlmostEqual(report.t95(31), 2.039513, places=5)
        self.assertAlmostEqual(report.t95(2), 4.302653, places=5)

    def test_one_run_has_no_interval_and_nan_is_left_out(self):
        s = report.stat_of([0.5])
        self.assertEqual(s.n, 1)
        self.assertTrue(math.isnan(s.half))
        self.assertEqual(report.fmt(s), "0.500")
        s = report.stat_of([0.5, float("nan"), None, 0.7])
        self.assertEqual(s.n, 2)


class Report(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.out = tempfile.mkdtemp(prefix="eval-report-")
        done = subprocess.run(
            [sys.executable, os.path.join(SOURCE, "tools/roomwise_eval_report.py"),
             "--results", os.path.join(FIXTURE, "results"), "--timings",
             os.path.join(FIXTURE, "timings.tsv"), "--out-dir", cls.out],
            capture_output=True, text=True, check=True)
        with open(os.path.join(cls.out, "results.md"), encoding="utf-8") as f:
            cls.md = f.read()
        cls.stdout = done.stdout

    def test_summary_intervals_match_scipy(self):
        rows = {r[0]: r for r in table_rows(self.md, "| strategy | runs |")}
        self.assertEqual(list(rows), ["aware", "blind"])  # the report's strategy order
        # aware seed 3 is left out by the timings (too many submissions not sent).
        aware = [r for r in runs_of("aware") if r["seed"] != 3]
        blind = runs_of("blind")
        self.assertEqual(rows["aware"][1], "2")
        self.assertEqual(rows["blind"][1], "3")
        for name, runs in (("aware", aware), ("blind", blind)):
            mean, half = scipy_interval([r["metrics"]["first_attempt_success"] for r in runs])
            self.assertEqual(rows[name][4], f"{mean:.3f} ± {half:.3f}", name)
            mean, half = scipy_interval([r["metrics"]["completion_mean_s"] / 60 for r in runs])
            self.assertEqual(rows[name][6], f"{mean:.1f} ± {half:.1f}", name)

    def test_paired_difference_matches_scipy(self):
        rows = table_rows(self.md, "| difference | first-attempt success |")
        self.assertEqual(rows[0][0], "aware − blind")
        by_seed = {r["seed"]: r for r in runs_of("blind")}
        d = [a["metrics"]["first_attempt_success"] - by_seed[a["seed"]]["metrics"]["first_attempt_success"]
             for a in runs_of("aware") if a["seed"] != 3]
        mean, half = scipy_interval(d)
        self.assertEqual(rows[0][1], f"{mean:.3f} ± {half:.3f}")

    def test_learning_curve_and_runs(self):
        curve = table_rows(self.md, "| day | aware | blind |")
        self.assertEqual([r[0] for r in curve], ["0", "1", "2"])
        runs = table_rows(self.md, "| strategy | seed | submitted |")
        self.assertEqual(len(runs), 6)
        self.assertIn(["aware (left out)", "3"], [r[:2] for r in runs])
        left_out = table_rows(self.md, "| strategy | seed | submissions not sent |")
        self.assertEqual(left_out[0][:3], ["aware", "3", "40"])
        self.assertEqual(self.stdout, self.md)

    def test_paired_p95_matches_scipy(self):
        p95 = {}

        def spread_p95(doc):  # the fixture's p95 are equal; make the differences differ by seed
            doc["metrics"]["completion_p95_s"] += 60 * doc["seed"] ** 2 * (doc["strategy"] == "aware")
            p95[(doc["strategy"], doc["seed"])] = doc["metrics"]["completion_p95_s"]
        md = self.report_of_modified(spread_p95)
        rows = table_rows(md, "| difference | first-attempt success |")
        self.assertEqual(rows[0][0], "aware − blind")
        d = [(p95[("aware", s)] - p95[("blind", s)]) / 60 for s in (1, 2, 3)]
        self.assertEqual(rows[0][6], interval_text(d, 1))
        self.assertNotEqual(rows[0][6], "0.0 ± 0.0")

    def test_ratios_are_per_seed_and_match_scipy(self):
        rows = {r[0]: r for r in table_rows(self.md, "| ratio | failed trips per completed |")}
        by_seed = {r["seed"]: r for r in runs_of("blind")}
        for col, key, digits in ((1, "failed_trips_per_completed", 3), (2, "execute_completed", 4),
                                 (4, "completion_p95_s", 3)):
            v = [a["metrics"][key] / by_seed[a["seed"]]["metrics"][key]
                 for a in runs_of("aware") if a["seed"] != 3]
            self.assertEqual(rows["aware / blind"][col], interval_text(v, digits), key)
        # Not the ratio of the means.
        a = [r["metrics"]["failed_trips_per_completed"] for r in runs_of("aware") if r["seed"] != 3]
        b = [by_seed[r["seed"]]["metrics"]["failed_trips_per_completed"]
             for r in runs_of("aware") if r["seed"] != 3]
        self.assertNotEqual(rows["aware / blind"][1].split(" ")[0], f"{sum(a) / sum(b):.3f}")

    def test_learning_curve_per_weekday_matches_scipy(self):
        rows = table_rows(self.md, "| strategy | day | Mon | Tue |")
        aware = [r for r in runs_of("aware") if r["seed"] != 3]
        self.assertEqual([r[:2] for r in rows],
                         [[s, str(d)] for s in ("aware", "blind") for d in range(3)])
        by = {(r[0], r[1]): r for r in rows}
        for d in (0, 1, 2):
            for w in range(5):
                if d == 0:
                    v = [r["metrics"]["learning_curve"][0]["mae_prior_working_hours_by_weekday"][w]
                         for r in aware]
                else:
                    v = [r["metrics"]["learning_curve"][d - 1]["mae_working_hours_by_weekday"][w]
                         for r in aware]
                self.assertEqual(by[("aware", str(d))][2 + w], interval_text(v, 3), (d, w))
        # The fixture's days are Mondays: Monday learns, Tuesday keeps its prior.
        self.assertNotEqual(by[("aware", "2")][2], by[("aware", "0")][2])
        self.assertEqual(by[("aware", "2")][3], by[("aware", "0")][3])

    def test_a_labelled_folder_is_a_strategy_of_its_own(self):
        results = os.path.join(FIXTURE, "results")
        out = tempfile.mkdtemp(prefix="eval-report-labelled-")
        subprocess.run(
            [sys.executable, os.path.join(SOURCE, "tools/roomwise_eval_report.py"),
             "--results", f"{results},{results}:thesis", "--out-dir", out],
            capture_output=True, text=True, check=True)
        with open(os.path.join(out, "results.md"), encoding="utf-8") as f:
            md = f.read()
        rows = table_rows(md, "| strategy | runs |")
        self.assertEqual([r[0] for r in rows], ["aware", "aware-thesis", "blind", "blind-thesis"])
        pairs = {r[0]: r for r in table_rows(md, "| difference | first-attempt success |")}
        self.assertIn("aware-thesis − blind", pairs)
        self.assertEqual(pairs["aware-thesis − aware"][1], "0.000 ± 0.000")  # the same documents
        self.assertEqual(pairs["aware-thesis − blind"][1], pairs["aware − blind"][1])
        self.assertNotIn("aware-thesis − aware-thesis", pairs)
        self.assertEqual(report.results_spec("a/b:thesis"), ("a/b", "thesis"))
        self.assertEqual(report.results_spec("a/b"), ("a/b", ""))

    def test_plots_in_svg_and_png(self):
        for name in ("first_attempt_success", "distance_per_completed", "completion_time",
                     "learning_curve", "learning_weekday"):
            with open(os.path.join(self.out, name + ".png"), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n", name)
            with open(os.path.join(self.out, name + ".svg"), encoding="utf-8") as f:
                self.assertIn("<svg", f.read(), name)

    def test_no_deadline_table_without_deadlines(self):
        self.assertNotIn("**Deadlines**", self.md)

    @staticmethod
    def report_of_modified(modify):
        """The report (results.md) of the fixture's documents after modify(doc) on each."""
        results = tempfile.mkdtemp(prefix="eval-report-modified-")
        for path in glob.glob(os.path.join(FIXTURE, "results", "*.json")):
            with open(path, encoding="utf-8") as f:
                doc = json.load(f)
            modify(doc)
            with open(os.path.join(results, os.path.basename(path)), "w", encoding="utf-8") as f:
                json.dump(doc, f)
        out = tempfile.mkdtemp(prefix="eval-report-out-")
        subprocess.run(
            [sys.executable, os.path.join(SOURCE, "tools/roomwise_eval_report.py"),
             "--results", results, "--out-dir", out], capture_output=True, text=True, check=True)
        with open(os.path.join(out, "results.md"), encoding="utf-8") as f:
            return f.read()

    def test_deadline_misses_when_present(self):
        misses = {}

        def add_deadlines(doc):
            doc["metrics"]["deadline_tasks"] = 20
            doc["metrics"]["deadline_misses"] = doc["seed"] + (0 if doc["strategy"] == "aware" else 5)
            misses.setdefault(doc["strategy"], []).append(doc["metrics"]["deadline_misses"])
        md = self.report_of_modified(add_deadlines)
        rows = {r[0]: r for r in table_rows(md, "| strategy | runs | tasks with a deadline |")}
        self.assertEqual(set(rows), {"aware", "blind"})
        for name, v in misses.items():
            mean, half = scipy_interval(v)
            self.assertEqual(rows[name][3], f"{mean:.1f} ± {half:.1f}", name)
            self.assertEqual(rows[name][2], "20.0 ± 0.0", name)

    def test_no_attempt_floor_table_without_the_audit(self):
        # The real fleet's documents (the fixture) carry no audit.
        self.assertNotIn("**Attempt floor audit**", self.md)

    def test_attempt_floor_audit_when_present(self):
        def add_audit(doc):
            below = 0 if doc["strategy"] == "aware" else 10 * doc["seed"]
            doc["metrics"]["attempt_floor_audit"] = {
                "floor": 0.1, "goals": 100, "below_seen_open": 2, "below_deadline": 1,
                "below_unexplained": below, "goals_no_door": 7, "goals_inside_room": 3}
        md = self.report_of_modified(add_audit)
        self.assertIn("less than 0.10 at the expected arrival", md)
        rows = {r[0]: r for r in table_rows(md, "| strategy | runs | goals behind a door |")}
        self.assertEqual(rows["aware"][5], "0.0 ± 0.0")
        mean, half = scipy_interval([10 * s for s in sorted({d["seed"] for d in runs_of("blind")})])
        self.assertEqual(rows["blind"][5], f"{mean:.1f} ± {half:.1f}")
        self.assertEqual(rows["blind"][3], "2.0 ± 0.0")
        self.assertEqual(rows["aware"][6], "7.0 ± 0.0 / 3.0 ± 0.0")

    def test_unknown_flag_is_an_error(self):
        done = subprocess.run(
            [sys.executable, os.path.join(SOURCE, "tools/roomwise_eval_report.py"),
             "--results", FIXTURE, "--out-dir", self.out, "--no-such-flag", "1"],
            capture_output=True, text=True)
        self.assertEqual(done.returncode, 2)
        self.assertIn("--no-such-flag", done.stderr)


if __name__ == "__main__":
    unittest.main()
