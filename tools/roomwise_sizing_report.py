#!/usr/bin/env python3
"""roomwise-sizing-report: the fleet-sizing plot and table from the sizing.tsv that
`roomwise-whatif --robots A..B` writes (one row per fleet size, strategy and seed).

    roomwise_sizing_report.py --sizing var/sizing/sizing.tsv --out-dir var/sizing/report

writes sizing.md (per strategy and fleet size: the mean over seeds and its 95 % t-interval of
completed tasks per hour, completion mean and p95, first-attempt success; also printed) and the
plot sizing.svg / sizing.png: throughput and completion time against the number of robots, the
question a facility manager asks first. Intervals use scipy.stats.t; read with pandas, drawn with
matplotlib (python3-scipy, python3-pandas, python3-matplotlib from Debian).
"""
import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402
from scipy import stats  # noqa: E402

COLUMNS = ["robots", "strategy", "seed", "submitted", "completed", "throughput_per_h",
           "completion_mean_min", "completion_p95_min", "first_attempt_success"]
COLOURS = ["#2b8a3e", "#c92a2a", "#1971c2", "#e67700", "#862e9c", "#495057"]
METRICS = [("throughput_per_h", "completed per hour", 1),
           ("completion_mean_min", "completion mean (min)", 1),
           ("completion_p95_min", "completion p95 (min)", 1),
           ("first_attempt_success", "first-attempt success", 3)]


def interval(values):
    """Mean and the half-width of its 95 % t-interval (NaN half-width for one value)."""
    v = [float(x) for x in values if math.isfinite(float(x))]
    if not v:
        return math.nan, math.nan
    mean = sum(v) / len(v)
    if len(v) < 2:
        return mean, math.nan
    sd = math.sqrt(sum((x - mean) ** 2 for x in v) / (len(v) - 1))
    return mean, float(stats.t.ppf(0.975, len(v) - 1)) * sd / math.sqrt(len(v))


def summarise(df):
    """One row per strategy and fleet size: n seeds and (mean, half) of each metric."""
    rows = []
    for (strategy, robots), g in df.groupby(["strategy", "robots"], sort=True):
        row = {"strategy": strategy, "robots": int(robots), "seeds": len(g)}
        for key, _, _ in METRICS:
            row[key] = interval(g[key])
        rows.append(row)
    return rows


def fmt(pair, digits):
    mean, half = pair
    if not math.isfinite(mean):
        return "-"
    if not math.isfinite(half):
        return f"{mean:.{digits}f}"
    return f"{mean:.{digits}f} ± {half:.{digits}f}"


def markdown(rows, source):
    md = [f"# Fleet sizing\n\nFrom `{source}`: mean over seeds, ± the 95 % t-interval.\n\n",
          "| strategy | robots | seeds | " + " | ".join(m[1] for m in METRICS) + " |\n",
          "|---|---|---|" + "---|" * len(METRICS) + "\n"]
    for r in rows:
        md.append(f"| {r['strategy']} | {r['robots']} | {r['seeds']} | " +
                  " | ".join(fmt(r[k], d) for k, _, d in METRICS) + " |\n")
    return "".join(md)


def plot(rows, out_dir):
    fig, (left, right) = plt.subplots(1, 2, figsize=(9.0, 3.4))
    strategies = sorted({r["strategy"] for r in rows})
    for i, s in enumerate(strategies):
        mine = [r for r in rows if r["strategy"] == s]
        x = [r["robots"] for r in mine]

        def series(key):
            means = [r[key][0] for r in mine]
            halves = [r[key][1] if math.isfinite(r[key][1]) else 0.0 for r in mine]
            return means, halves

        colour = COLOURS[i % len(COLOURS)]
        m, h = series("throughput_per_h")
        left.errorbar(x, m, yerr=h, marker="o", capsize=3, color=colour, label=s)
        m, h = series("completion_mean_min")
        right.errorbar(x, m, yerr=h, marker="o", capsize=3, color=colour, label=f"{s} mean")
        m, h = series("completion_p95_min")
        right.errorbar(x, m, yerr=h, marker="s", linestyle="--", capsize=3, color=colour,
                       label=f"{s} p95")
    left.set_title("Execute tasks completed per simulated hour", fontsize=10)
    right.set_title("Completion time from submission (min)", fontsize=10)
    for ax in (left, right):
        ax.set_xlabel("robots (mean over seeds; whiskers: 95 % t-interval)", fontsize=8)
        ax.grid(color="#ddd")
        ax.set_ylim(bottom=0)
        ax.legend(fontsize=7)
    fig.tight_layout()
    for ext in ("svg", "png"):
        fig.savefig(os.path.join(out_dir, f"sizing.{ext}"), dpi=100)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(prog="roomwise-sizing-report", allow_abbrev=False,
                                description=__doc__.split("\n\n")[0])
    p.add_argument("--sizing", required=True, help="sizing.tsv of roomwise-whatif --robots A..B")
    p.add_argument("--out-dir", required=True, help="where sizing.md and the plot go")
    a = p.parse_args(argv)
    try:
        df = pd.read_csv(a.sizing, sep="\t")
    except (OSError, pd.errors.ParserError, pd.errors.EmptyDataError) as e:
        sys.stderr.write(f"roomwise-sizing-report: cannot read {a.sizing}: {e}\n")
        return 2
    missing = [c for c in COLUMNS if c not in df.columns]
    if missing or df.empty:
        sys.stderr.write(f"roomwise-sizing-report: {a.sizing} is not a sizing table "
                         f"(missing columns: {', '.join(missing) or 'none'}; rows: {len(df)})\n")
        return 2
    rows = summarise(df)
    os.makedirs(a.out_dir, exist_ok=True)
    plot(rows, a.out_dir)
    md = markdown(rows, a.sizing)
    with open(os.path.join(a.out_dir, "sizing.md"), "w", encoding="utf-8") as f:
        f.write(md)
    sys.stdout.write(md)
    return 0


if __name__ == "__main__":
    sys.exit(main())
