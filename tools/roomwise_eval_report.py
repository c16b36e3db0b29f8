#!/usr/bin/env python3
"""roomwise-eval-report: the evaluation report from the results documents that
`roomwise-eval-metrics collect` writes (one JSON file per strategy and seed; scripts/roomwise-eval
runs the fleet and calls both).

    roomwise_eval_report.py --results DIR[:LABEL][,DIR[:LABEL]...] --out-dir docs/evaluation
        [--timings timings.tsv[,timings.tsv...]] [--max-unsent 0.01]

writes results.md (mean and 95 % t-interval over seeds, paired differences and per-seed ratios,
learning curve overall and per weekday, day by day with two days or more, the ranked weight
sweep, runs; also printed) and the plots first_attempt_success, distance_per_completed,
completion_time, learning_curve and learning_weekday as SVG and PNG. DIR:LABEL names the
strategies of that folder's documents STRATEGY-LABEL (e.g. aware run with --dispatch-policy
thesis as aware-thesis), so runs of one strategy with other settings sit beside the defaults;
each labelled strategy is paired with blind and with its own unlabelled strategy.
Intervals use Student's t quantile from scipy.stats.t; the tables are read with pandas and drawn
with matplotlib (python3-scipy, python3-pandas, python3-matplotlib from Debian).
"""
import argparse
import functools
import json
import math
import os
import sys
from dataclasses import dataclass, field

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402
from scipy import stats  # noqa: E402

NAN = float("nan")
COLOURS = ["#2b8a3e", "#c92a2a", "#1971c2", "#e67700", "#862e9c", "#495057"]
PAIRS = [("aware", "blind"), ("aware", "nearest"), ("oracle", "aware"), ("oracle", "blind"),
         ("state-oracle", "aware"), ("state-oracle", "blind")]
WEEKDAYS = ["", "Mon", "Tue", "Wed", "Thu", "Fri", "Sat", "Sun"]


def finite(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


@dataclass
class Stat:
    """Mean and the half-width of its 95 % t-interval over runs (NaN half-width for one run)."""
    mean: float = NAN
    half: float = NAN
    n: int = 0


def t95(df):
    """Two-sided 95 % quantile of Student's t with `df` degrees of freedom."""
    return float(stats.t.ppf(0.975, df)) if df >= 1 else NAN


def stat_of(values):
    v = [float(x) for x in values if finite(x)]
    s = Stat(n=len(v))
    if not v:
        return s
    s.mean = sum(v) / len(v)
    if len(v) >= 2:
        sd = math.sqrt(sum((x - s.mean) ** 2 for x in v) / (len(v) - 1))
        s.half = t95(len(v) - 1) * sd / math.sqrt(len(v))
    return s


def fmt(v, digits=3, scale=1.0):
    if isinstance(v, Stat):
        if v.n == 0:
            return "n/a"
        out = fmt(v.mean * scale, digits)
        if math.isfinite(v.half):
            out += " ± " + fmt(v.half * scale, digits)
        return out
    if not finite(v):
        return "n/a"
    return f"{v:.{digits}f}"


def num(m, key):
    """A number of a JSON object; NaN when absent, null (NaN written by nlohmann) or not one."""
    if isinstance(m, dict) and finite(m.get(key)):
        return float(m[key])
    return NAN


def dump(v):
    """A JSON value as nlohmann's dump() writes it (the C++ report printed these as they are)."""
    return json.dumps(v, ensure_ascii=False)


@dataclass
class StrategyRuns:
    """The runs (one per seed) of one strategy."""
    strategy: str
    runs: list = field(default_factory=list)
    base: str = ""  # the documents' own strategy (without a DIR:LABEL label)

    def __post_init__(self):
        self.base = self.base or self.strategy

    def stat(self, key, scale=1.0):
        return stat_of(num(r["metrics"], key) * scale for r in self.runs)

    def mae_after(self, d):
        """Learned-model error after day d (1-based; 0: the prior), over the runs."""
        v = []
        for r in self.runs:
            c = r["metrics"].get("learning_curve") or []
            if d == 0 and c:
                v.append(num(c[0], "mae_prior_working_hours"))
            if 1 <= d <= len(c):
                v.append(num(c[d - 1], "mae_working_hours"))
        return stat_of(v)

    def day_stat(self, d, key):
        """A per-day metric (metrics.per_day[d - 1][key]) over the runs."""
        v = []
        for r in self.runs:
            per_day = r["metrics"].get("per_day")
            if per_day is not None and 1 <= d <= len(per_day):
                v.append(num(per_day[d - 1], key))
        return stat_of(v)

    def mae_by_weekday_after(self, d, w):
        """The learned model's error on weekday w (0 = Monday .. 4 = Friday, working hours) after
        day d (1-based; 0: the prior), over the runs: learning_curve[d - 1]'s
        mae_working_hours_by_weekday[w], whatever weekday day d itself was."""
        v = []
        for r in self.runs:
            c = r["metrics"].get("learning_curve") or []
            if d == 0 and c:
                by = c[0].get("mae_prior_working_hours_by_weekday") or []
            elif 1 <= d <= len(c):
                by = c[d - 1].get("mae_working_hours_by_weekday") or []
            else:
                by = []
            if 0 <= w < len(by):
                v.append(num({"x": by[w]}, "x"))
        return stat_of(v)

    def weekdays(self):
        """How many weekdays the runs' learning curves split the error into (5: Mon-Fri)."""
        return max((len(c[0].get("mae_working_hours_by_weekday") or [])
                    for c in (r["metrics"].get("learning_curve") for r in self.runs) if c),
                   default=0)

    def mae_weekday_after(self, d):
        return self.day_stat(1, "mae_prior_day_weekday") if d == 0 else self.day_stat(
            d, "mae_day_weekday")

    def days(self):
        return max((len(r["metrics"].get("learning_curve") or []) for r in self.runs), default=0)


def strategy_rank(s):
    order = ["aware", "blind", "nearest", "oracle"]
    return order.index(s) if s in order else len(order)


def execute_possibility(r):
    """The execute.possibility weight a run used (proto JSON leaves out zero values)."""
    w = r.get("weights")
    if not isinstance(w, dict) or "execute" not in w:
        return NAN
    e = w["execute"]
    return num(e, "possibility") if "possibility" in e else 0.0


def paired(a, b, key, scale=1.0):
    """Per-seed differences a - b of `key` (runs matched on the seed: the same workload)."""
    return stat_of((num(ra["metrics"], key) - num(rb["metrics"], key)) * scale
                   for ra in a.runs for rb in b.runs if ra["seed"] == rb["seed"])


def ratio(a, b, key, scale=1.0):
    """Per-seed ratios a / b of `key` (seeds where b is 0 or either is missing are left out; a
    scale cancels)."""
    return stat_of(num(ra["metrics"], key) / num(rb["metrics"], key)
                   for ra in a.runs for rb in b.runs if ra["seed"] == rb["seed"]
                   and num(rb["metrics"], key) != 0)


# (key, digits, scale) of the paired-difference and ratio tables' columns, in order.
PAIRED_COLUMNS = [("first_attempt_success", 3, 1.0), ("failed_trips_per_completed", 2, 1.0),
                  ("completion_mean_s", 1, 1 / 60.0), ("execute_completed", 0, 1.0),
                  ("distance_per_completed_m", 1, 1.0), ("completion_p95_s", 1, 1 / 60.0)]
RATIO_COLUMNS = [("failed_trips_per_completed", 3, 1.0), ("execute_completed", 4, 1.0),
                 ("completion_mean_s", 3, 1.0), ("completion_p95_s", 3, 1.0)]


def comparison_rows(pairs, by_name, sign, compare, columns):
    """One table row per pair: `a sign b` and compare(a, b, key, scale) for each column."""
    return "".join(
        f"| {a} {sign} {b} |" + "".join(
            f" {fmt(compare(by_name[a], by_name[b], key, scale), digits)} |"
            for key, digits, scale in columns) + "\n"
        for a, b in pairs)


def pairs_of(by_name):
    """The fixed PAIRS present, then every labelled strategy (STRATEGY-LABEL, from DIR:LABEL)
    against blind and against its own unlabelled strategy."""
    pairs = [(a, b) for a, b in PAIRS if a in by_name and b in by_name]
    for name, sr in by_name.items():
        base = sr.base
        if name == base:
            continue
        for b in ("blind", base):
            if b in by_name and b != name and (name, b) not in pairs:
                pairs.append((name, b))
    return pairs


def paired_day(a, b, d, key):
    def day_value(r):
        per_day = r["metrics"].get("per_day")
        return num(per_day[d - 1], key) if per_day is not None and 1 <= d <= len(per_day) else NAN
    return stat_of(day_value(ra) - day_value(rb)
                   for ra in a.runs for rb in b.runs if ra["seed"] == rb["seed"])


def split_list(v):
    return [x for x in (v or "").split(",") if x]


def read_unsent(timings_files):
    """Submissions still queued in the simulator at a day's end, per (seed, strategy), from
    roomwise-eval's timings.tsv files (warm-up rows and unknown counts left out)."""
    unsent = {}
    for path in timings_files:
        t = pd.read_csv(path, sep="\t", dtype=str, keep_default_na=False)
        t = t.iloc[:, :5]
        t.columns = ["seed", "strategy", "day", "wall", "not_sent"]
        t = t[(t["day"] != "warm-up") & (t["not_sent"] != "") & (t["not_sent"] != "?")]
        for (seed, strategy), n in t.assign(not_sent=t["not_sent"].astype(int)).groupby(
                ["seed", "strategy"])["not_sent"].sum().items():
            key = (int(seed), strategy)
            unsent[key] = unsent.get(key, 0) + int(n)
    return unsent


def results_spec(entry):
    """DIR or DIR:LABEL -> (DIR, LABEL or "")."""
    d, sep, label = entry.rpartition(":")
    return (d, label) if sep and d and label and "/" not in label else (entry, "")


def load(results_dirs, timings_files, max_unsent):
    files = []
    for entry in results_dirs:
        d, label = results_spec(entry)
        files += [(os.path.join(d, name), label) for name in os.listdir(d) if name.endswith(".json")]
    files.sort()
    unsent = read_unsent(timings_files)
    by_name, left_out, excluded = {}, [], []
    for path, label in files:
        with open(path, encoding="utf-8") as f:
            r = json.load(f)
        r.setdefault("seed", 1)
        base = r["strategy"]
        if label:
            r["strategy"] = f"{base}-{label}"
        key = (int(r["seed"]), base)
        submitted = num(r["metrics"], "execute_submitted")
        if key in unsent:
            r["submissions_not_sent"] = unsent[key]
            if unsent[key] > max_unsent * submitted:
                excluded.append(f"| {key[1]} | {key[0]} | {unsent[key]} | {fmt(submitted, 0)} |\n")
                r["left_out"] = True
                left_out.append(r)
                continue
        by_name.setdefault(r["strategy"], StrategyRuns(r["strategy"], base=base)).runs.append(r)

    def order(a, b):
        ra, rb = strategy_rank(a.base), strategy_rank(b.base)
        if ra != rb:
            return -1 if ra < rb else 1
        ra, rb = int(a.base != a.strategy), int(b.base != b.strategy)  # unlabelled first
        if ra != rb:
            return -1 if ra < rb else 1
        pa, pb = execute_possibility(a.runs[0]), execute_possibility(b.runs[0])
        return -1 if pa < pb else (1 if pb < pa else 0)
    ordered = sorted((by_name[k] for k in sorted(by_name)), key=functools.cmp_to_key(order))
    return ordered, left_out, excluded


# ---- plots --------------------------------------------------------------------------------------

def save(fig, out_dir, name):
    for ext in ("svg", "png"):
        fig.savefig(os.path.join(out_dir, f"{name}.{ext}"), dpi=100)
    plt.close(fig)


def bar_chart(out_dir, name, bars, title, y_max=None):
    """Bars of the mean with the 95 % t-interval as whiskers."""
    fig, ax = plt.subplots(figsize=(5.6, 3.0))
    labels = [b[0] for b in bars]
    means = [b[1].mean if math.isfinite(b[1].mean) else 0.0 for b in bars]
    halves = [b[1].half if math.isfinite(b[1].half) else 0.0 for b in bars]
    ax.bar(labels, means, yerr=halves, capsize=6, color=[COLOURS[i % 6] for i in range(len(bars))])
    for i, (m, h) in enumerate(zip(means, halves)):
        ax.annotate(f"{m:.2f}", (i, m + h), ha="center", va="bottom", fontsize=8)
    if y_max:
        ax.set_ylim(0, y_max)
    ax.set_title(title, fontsize=10)
    ax.set_xlabel("mean over seeds; whiskers: 95 % t-interval", fontsize=8, color="#555")
    ax.grid(axis="y", color="#ddd")
    fig.tight_layout()
    save(fig, out_dir, name)


def completion_chart(out_dir, all_runs):
    """Completion time percentiles (means over the runs) per strategy."""
    fig, ax = plt.subplots(figsize=(5.6, 3.0))
    for i, sr in enumerate(all_runs):
        def get(k):
            v = sr.stat(k).mean
            return v / 60 if math.isfinite(v) else 0.0
        p25, p50, p75, p95 = (get(k) for k in ("completion_p25_s", "completion_p50_s",
                                               "completion_p75_s", "completion_p95_s"))
        ax.add_patch(plt.Rectangle((i - 0.25, p25), 0.5, p75 - p25, facecolor=COLOURS[i % 6],
                                   alpha=0.6, edgecolor="black"))
        ax.plot([i - 0.25, i + 0.25], [p50, p50], color="black", linewidth=2)
        ax.plot([i, i], [p75, p95], color="black")
        # The mean's 95 % interval over the seeds beside the box.
        mean = sr.stat("completion_mean_s", 1 / 60)
        if math.isfinite(mean.mean):
            ax.errorbar([i + 0.35], [mean.mean],
                        yerr=[[mean.half if math.isfinite(mean.half) else 0.0]], fmt="o",
                        color="black", capsize=4, markersize=3)
    ax.set_xticks(range(len(all_runs)), [sr.strategy for sr in all_runs])
    ax.set_xlim(-0.6, max(len(all_runs), 1) - 0.4)
    ax.set_ylim(bottom=0)
    ax.autoscale(axis="y")
    ax.set_title("Completion time from submission, simulated minutes\n"
                 "(p25-p75 box, median, p95; dot: mean with 95 % t-interval)", fontsize=9)
    ax.set_xlabel("percentiles averaged over seeds", fontsize=8, color="#555")
    ax.grid(axis="y", color="#ddd")
    fig.tight_layout()
    save(fig, out_dir, "completion_time")


def learning_chart(out_dir, all_runs):
    """The learned model's error day by day (mean over seeds, 95 % band), from the prior."""
    by_weekday = all(sr.mae_weekday_after(1).n > 0 for sr in all_runs)
    fig, ax = plt.subplots(figsize=(5.6, 3.0))
    days = max([1] + [sr.days() for sr in all_runs])
    for i, sr in enumerate(all_runs):
        xs, means, lo, hi = [], [], [], []
        for d in range(sr.days() + 1):
            s = sr.mae_weekday_after(d) if by_weekday else sr.mae_after(d)
            if math.isfinite(s.mean):
                h = s.half if math.isfinite(s.half) else 0.0
                xs.append(d), means.append(s.mean), lo.append(s.mean - h), hi.append(s.mean + h)
        ax.plot(xs, means, color=COLOURS[i % 6], linewidth=2, label=sr.strategy)
        ax.fill_between(xs, lo, hi, color=COLOURS[i % 6], alpha=0.15)
    ax.set_xticks(range(days + 1), ["prior"] + [f"day {d}" for d in range(1, days + 1)])
    ax.set_ylim(0, 0.5)
    ax.set_title("Learned vs true open possibility, MAE (working hours"
                 + (" of the days' weekday" if by_weekday else "") + ")", fontsize=9)
    ax.set_xlabel("mean over seeds; band: 95 % t-interval", fontsize=8, color="#555")
    ax.grid(axis="y", color="#ddd")
    if all_runs:
        ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    save(fig, out_dir, "learning_curve")


def learning_weekday_chart(out_dir, all_runs):
    """Per strategy, the learned model's error on each weekday after every day (mean over seeds,
    95 % band): how each weekday's slots learn from that weekday's days and from the others."""
    shown = [sr for sr in all_runs if sr.weekdays() > 0]
    n = max(len(shown), 1)
    cols = min(n, 3)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols + 0.8, 2.6 * rows + 0.4), sharey=True,
                             squeeze=False)
    days = max([1] + [sr.days() for sr in shown])
    for ax in axes.flat[len(shown):]:
        ax.set_visible(False)
    for ax, sr in zip(axes.flat, shown):
        for w in range(sr.weekdays()):
            xs, means, lo, hi = [], [], [], []
            for d in range(sr.days() + 1):
                s = sr.mae_by_weekday_after(d, w)
                if math.isfinite(s.mean):
                    h = s.half if math.isfinite(s.half) else 0.0
                    xs.append(d), means.append(s.mean), lo.append(s.mean - h), hi.append(s.mean + h)
            ax.plot(xs, means, color=COLOURS[w % 6], linewidth=1.5, label=WEEKDAYS[w + 1])
            ax.fill_between(xs, lo, hi, color=COLOURS[w % 6], alpha=0.15)
        ax.set_title(sr.strategy, fontsize=9)
        step = max(1, (days + 9) // 10)
        ax.set_xticks(range(0, days + 1, step))
        ax.set_xlabel("after day (0: prior)", fontsize=8, color="#555")
        ax.grid(axis="y", color="#ddd")
    axes[0][0].set_ylim(0, 0.35)
    axes[0][0].set_ylabel("MAE, working hours", fontsize=8)
    if shown:
        axes[0][0].legend(fontsize=7, loc="upper right")
    fig.suptitle("Learned vs true open possibility per weekday (mean over seeds; band: 95 % "
                 "t-interval)", fontsize=9)
    fig.tight_layout()
    save(fig, out_dir, "learning_weekday")


# ---- tables -------------------------------------------------------------------------------------

def markdown(all_runs, left_out, excluded, max_unsent):
    md = ["Mean ± half-width of the 95 % t-interval over the runs (one run per seed; no interval "
          "with one run).\n\n"]
    md.append("| strategy | runs | submitted | completed | first-attempt success | failed trips per "
              "completed | completion mean (min) | completion p95 (min) | gather tasks | MAE working "
              "hours (last day) |\n|---|---|---|---|---|---|---|---|---|---|\n")
    for sr in all_runs:
        md.append(f"| {sr.strategy} | {len(sr.runs)} | {fmt(sr.stat('execute_submitted'), 0)} | "
                  f"{fmt(sr.stat('execute_completed'), 0)} | {fmt(sr.stat('first_attempt_success'))} | "
                  f"{fmt(sr.stat('failed_trips_per_completed'), 2)} | "
                  f"{fmt(sr.stat('completion_mean_s'), 1, 1 / 60.0)} | "
                  f"{fmt(sr.stat('completion_p95_s'), 1, 1 / 60.0)} | "
                  f"{fmt(sr.stat('gather_tasks'), 0)} | {fmt(sr.mae_after(sr.days()))} |\n")
    md.append("\n**Energy, distance and time** (fleet totals divided by completed execute tasks; hours "
              "per robot and simulated day)\n\n"
              "| strategy | distance per completed (m) | energy per completed (% battery) | distance on "
              "completed / never-completed execute / gather / charging (km) | driving h | charging h | "
              "gathering h | idle h |\n|---|---|---|---|---|---|---|---|\n")
    for sr in all_runs:
        km = " / ".join(fmt(sr.stat(k).mean / 1000, 2) for k in (
            "distance_completed_tasks_m", "distance_uncompleted_tasks_m", "distance_gather_m",
            "distance_charging_m"))
        md.append(f"| {sr.strategy} | {fmt(sr.stat('distance_per_completed_m'), 1)} | "
                  f"{fmt(sr.stat('energy_per_completed_pct'), 2)} | {km} | "
                  f"{fmt(sr.stat('driving_h_per_robot_day'), 2)} | "
                  f"{fmt(sr.stat('charging_h_per_robot_day'), 2)} | "
                  f"{fmt(sr.stat('gathering_h_per_robot_day'), 2)} | "
                  f"{fmt(sr.stat('idle_h_per_robot_day'), 2)} |\n")
    # Deadlines (issue 18): only when some run gave tasks a deadline (--deadline-fraction).
    if any(num(r["metrics"], "deadline_tasks") > 0 for sr in all_runs for r in sr.runs):
        md.append("\n**Deadlines** (execute tasks submitted with a deadline; a miss finished after "
                  "it or was unfinished when it passed)\n\n| strategy | runs | tasks with a "
                  "deadline | deadline misses | share missed |\n|---|---|---|---|---|\n")
        for sr in all_runs:
            share = stat_of(num(r["metrics"], "deadline_misses") / num(r["metrics"], "deadline_tasks")
                            for r in sr.runs if num(r["metrics"], "deadline_tasks") > 0)
            md.append(f"| {sr.strategy} | {len(sr.runs)} | {fmt(sr.stat('deadline_tasks'), 1)} | "
                      f"{fmt(sr.stat('deadline_misses'), 1)} | {fmt(share)} |\n")
    # The attempt-floor audit (issues 16, 18): fast-engine runs only (the real fleet's results
    # have no such field).
    def audit(r, key):
        return num(r["metrics"].get("attempt_floor_audit"), key)
    if any(finite(audit(r, "goals")) for sr in all_runs for r in sr.runs):
        floors = sorted({audit(r, "floor") for sr in all_runs for r in sr.runs
                         if finite(audit(r, "floor"))})
        md.append("\n**Attempt floor audit** (fast engine: execute goals behind a door the robot "
                  "had to pass, and those the active prediction gave less than "
                  f"{', '.join(fmt(f, 2) for f in floors)} at the expected arrival, by what allowed "
                  "them)\n\n| strategy | runs | goals behind a door | below: door seen open within "
                  "the hold | below: deadline | below: unexplained | other goals: no door / robot "
                  "already in the room |\n|---|---|---|---|---|---|---|\n")
        for sr in all_runs:
            def st(key):
                return stat_of(audit(r, key) for r in sr.runs)
            md.append(f"| {sr.strategy} | {len(sr.runs)} | {fmt(st('goals'), 1)} | "
                      f"{fmt(st('below_seen_open'), 1)} | {fmt(st('below_deadline'), 1)} | "
                      f"{fmt(st('below_unexplained'), 1)} | {fmt(st('goals_no_door'), 1)} / "
                      f"{fmt(st('goals_inside_room'), 1)} |\n")
    by_name = {sr.strategy: sr for sr in all_runs}
    pairs = pairs_of(by_name)
    if pairs:
        md.append("\n**Paired differences** (per seed, the same workload and door schedule for both; "
                  "mean ± 95 % t-interval; an interval that excludes 0 is a difference beyond the "
                  "run-to-run noise)\n\n| difference | first-attempt success | failed trips per "
                  "completed | completion mean (min) | completed | distance per completed (m) | "
                  "completion p95 (min) |\n|---|---|---|---|---|---|---|\n")
        md.append(comparison_rows(pairs, by_name, "−", paired, PAIRED_COLUMNS))
        md.append("\n**Per-seed ratios** a / b (mean ± 95 % t-interval over the seeds; 1: no "
                  "difference)\n\n| ratio | failed trips per completed | completed | completion "
                  "mean | completion p95 |\n|---|---|---|---|---|\n")
        md.append(comparison_rows(pairs, by_name, "/", ratio, RATIO_COLUMNS))
    days = max([0] + [sr.days() for sr in all_runs])
    md.append("\n**Learning curve**: MAE of the learned open possibilities against the truth, "
              "working hours of working days, after each day (day 0: the prior)\n\n| day |")
    md.append("".join(f" {sr.strategy} |" for sr in all_runs))
    md.append("\n|---|" + "---|" * len(all_runs) + "\n")
    for d in range(days + 1):
        md.append(f"| {d} |" + "".join(f" {fmt(sr.mae_after(d))} |" for sr in all_runs) + "\n")
    split = [sr for sr in all_runs if sr.weekdays() > 0]
    if split:
        n_wd = max(sr.weekdays() for sr in split)
        md.append("\n**Learning curve per weekday**: MAE of the learned open possibilities of each "
                  "weekday's working hours after each day (day 0: the prior), whatever weekday the "
                  "day was\n\n| strategy | day |" + "".join(f" {WEEKDAYS[w + 1]} |"
                                                         for w in range(n_wd))
                  + "\n|---|---|" + "---|" * n_wd + "\n")
        for sr in split:
            for d in range(sr.days() + 1):
                md.append(f"| {sr.strategy} | {d} |" + "".join(
                    f" {fmt(sr.mae_by_weekday_after(d, w))} |" for w in range(n_wd)) + "\n")
    if days >= 2:
        md.append("\n**Day by day**: first-attempt success of the execute tasks submitted that day, "
                  "and the MAE of the learned possibilities of that day's weekday (working hours) "
                  "after the day; day 0: the prior\n\n| day | weekday |")
        md.append("".join(f" {sr.strategy} first-attempt |" for sr in all_runs))
        md.append("".join(f" {sr.strategy} MAE |" for sr in all_runs))
        md.append("\n|---|---|" + "---|" * (2 * len(all_runs)) + "\n| 0 | |")
        md.append(" |" * len(all_runs))
        md.append("".join(f" {fmt(sr.day_stat(1, 'mae_prior_day_weekday'))} |" for sr in all_runs))
        md.append("\n")
        for d in range(1, days + 1):
            wd = all_runs[0].day_stat(d, "weekday") if all_runs else Stat()
            known = (wd.n and 1 <= wd.mean <= 7
                     and not (math.isfinite(wd.half) and wd.half > 0))
            md.append(f"| {d} | {WEEKDAYS[int(wd.mean)] if known else '?'} |")
            md.append("".join(f" {fmt(sr.day_stat(d, 'first_attempt_success'))} |"
                              for sr in all_runs))
            md.append("".join(f" {fmt(sr.day_stat(d, 'mae_day_weekday'))} |" for sr in all_runs))
            md.append("\n")
        if pairs:
            md.append("\n**Paired differences day by day** (per seed; does the gap grow as the "
                      "model learns?)\n\n| difference |")
            md.append("".join(f" first-attempt day {d} |" for d in range(1, days + 1)))
            md.append("".join(f" failed trips per completed day {d} |" for d in range(1, days + 1)))
            md.append("\n|---|" + "---|" * (2 * days) + "\n")
            for a, b in pairs:
                ra, rb = by_name[a], by_name[b]
                md.append(f"| {a} − {b} |")
                md.append("".join(f" {fmt(paired_day(ra, rb, d, 'first_attempt_success'))} |"
                                  for d in range(1, days + 1)))
                md.append("".join(
                    f" {fmt(paired_day(ra, rb, d, 'failed_trips_per_completed'), 2)} |"
                    for d in range(1, days + 1)))
                md.append("\n")
    # Weight sweep: every strategy ranked by first-attempt success, with its execute.possibility
    # weight, so a user can pick the weight for a building.
    if any(sr.strategy.startswith("sweep-p") for sr in all_runs):
        def by_success(a, b):
            ma, mb = a.stat("first_attempt_success").mean, b.stat("first_attempt_success").mean
            return -1 if ma > mb else (1 if mb > ma else 0)
        ranked = sorted(all_runs, key=functools.cmp_to_key(by_success))
        md.append("\n**Weight sweep**, ranked by first-attempt success (mean over the runs; the "
                  "other columns to weigh it against)\n\n| rank | strategy | execute.possibility | "
                  "gather | runs | first-attempt success | failed trips per completed | completed | "
                  "completion mean (min) | distance per completed (m) |\n"
                  "|---|---|---|---|---|---|---|---|---|---|\n")
        for rank, sr in enumerate(ranked, 1):
            th = (sr.runs[0].get("weights") or {}).get("thresholds") or {}
            gather = th.get("gatherEnabled") is True
            md.append(f"| {rank} | {sr.strategy} | {fmt(execute_possibility(sr.runs[0]), 1)} | "
                      f"{'on' if gather else 'off'} | {len(sr.runs)} | "
                      f"{fmt(sr.stat('first_attempt_success'))} | "
                      f"{fmt(sr.stat('failed_trips_per_completed'), 2)} | "
                      f"{fmt(sr.stat('execute_completed'), 0)} | "
                      f"{fmt(sr.stat('completion_mean_s'), 1, 1 / 60.0)} | "
                      f"{fmt(sr.stat('distance_per_completed_m'), 1)} |\n")
    md.append("\n**Runs**\n\n| strategy | seed | submitted | completed | first-attempt success | "
              "failed trips per completed | completion mean (min) | distance per completed (m) | "
              "submissions not sent | exe_rs id |\n|---|---|---|---|---|---|---|---|---|---|\n")
    for r in [r for sr in all_runs for r in sr.runs] + left_out:
        m = r["metrics"]
        name = r["strategy"] + (" (left out)" if "left_out" in r else "")
        md.append(f"| {name} | {dump(r['seed'])} | {dump(m.get('execute_submitted'))} | "
                  f"{dump(m.get('execute_completed'))} | {fmt(num(m, 'first_attempt_success'))} | "
                  f"{fmt(num(m, 'failed_trips_per_completed'), 2)} | "
                  f"{fmt(num(m, 'completion_mean_s') / 60, 1)} | "
                  f"{fmt(num(m, 'distance_per_completed_m'), 1)} | "
                  f"{dump(r['submissions_not_sent']) if 'submissions_not_sent' in r else '?'} | "
                  f"{dump(r['exe_rs_id']) if 'exe_rs_id' in r else '-'} |\n")
    if excluded:
        md.append(f"\n**Runs left out**: the server fell behind the clock (more than "
                  f"{fmt(100 * max_unsent, 0)} % of the run's tasks were still queued in the "
                  "simulator when the day ended), so the run did not get the same workload as the "
                  "others\n\n| strategy | seed | submissions not sent | tasks submitted |\n"
                  "|---|---|---|---|\n" + "".join(excluded))
    return "".join(md)


def main(argv=None):
    p = argparse.ArgumentParser(prog="roomwise-eval-report", allow_abbrev=False,
                                description=__doc__.split("\n\n")[0])
    p.add_argument("--results", required=True, help="folder(s) of result JSON, comma-separated; DIR:LABEL names "
                   "its strategies STRATEGY-LABEL")
    p.add_argument("--out-dir", required=True, help="where results.md and the plots go")
    p.add_argument("--timings", default="", help="roomwise-eval timings.tsv file(s), comma-separated")
    p.add_argument("--max-unsent", type=float, default=0.01,
                   help="leave out runs with more unsent submissions than this share")
    a = p.parse_args(argv)
    all_runs, left_out, excluded = load(split_list(a.results), split_list(a.timings), a.max_unsent)
    os.makedirs(a.out_dir, exist_ok=True)
    bar_chart(a.out_dir, "first_attempt_success",
              [(sr.strategy, sr.stat("first_attempt_success")) for sr in all_runs],
              "Execute tasks that succeed at the first attempt", 1.0)
    bar_chart(a.out_dir, "distance_per_completed",
              [(sr.strategy, sr.stat("distance_per_completed_m")) for sr in all_runs],
              "Fleet distance per completed execute task, m")
    completion_chart(a.out_dir, all_runs)
    learning_chart(a.out_dir, all_runs)
    learning_weekday_chart(a.out_dir, all_runs)
    md = markdown(all_runs, left_out, excluded, a.max_unsent)
    with open(os.path.join(a.out_dir, "results.md"), "w", encoding="utf-8") as f:
        f.write(md)
    sys.stdout.write(md)
    return 0


if __name__ == "__main__":
    sys.exit(main())
