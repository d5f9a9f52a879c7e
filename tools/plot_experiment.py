#!/usr/bin/python3
"""Plots one experiment of `mdock experiment NAME --out DIR` as the paper's figures.

Usage: /usr/bin/python3 tools/plot_experiment.py DIR

Reads DIR/summary.json and DIR/trials.csv and writes into DIR, by summary.json's
"experiment":
  repeatability   repeatability.png: one-time success rate per distance grade with 95 %
                  Wilson intervals and the paper's lowest rate (86.7 %), and the mean
                  docking time per grade (Fig. 18)
  comparison      comparison_times.png: mean docking time per departure location,
                  coordinated beside independent (Fig. 17); comparison_trajectories.png:
                  the two runs of summary.json's "trajectory_runs" in one top-down plot
                  (Fig. 16), when that key is there
  precision       precision.png: histograms of the final dxe and dalpha of the trials that
                  entered the directed state, with the eq. 8 bounds (+-) dashed
  trajectory,     trajectory.png, features.png, states.png of the run named by "run"
  interference    (tools/plot_run.py's figures, Fig. 11, 13, 14)

Needs only matplotlib and numpy (Debian's python3-matplotlib). The PNGs carry no
timestamp or version, so the same inputs give the same bytes. A missing or malformed input
stops the script with one line on stderr naming the file, and exit status 1.
"""

import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_run  # noqa: E402  (exits with a message when matplotlib is missing)
from plot_run import InputError, np, plt, matplotlib  # noqa: E402
import matplotlib.ticker  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

PROG = "plot_experiment.py"

TRIALS_COLUMNS = [
    "index", "seed", "experiment", "group", "group_value", "mode", "profile", "start_x_m",
    "start_y_m", "start_yaw_deg", "success", "failure", "time_s", "child_path_m",
    "mother_rotation_rad", "entered_directed", "final_dxe_cm", "final_dalpha_deg",
    "retries", "c4_events", "frames",
]
TRIALS_TEXT_COLUMNS = {"experiment", "mode", "profile", "failure"}
TRIALS_FLAG_COLUMNS = ("success", "entered_directed")
# May be nan (final_* when the child never entered directed; time_s of a failure).
TRIALS_NAN_COLUMNS = {"final_dxe_cm", "final_dalpha_deg", "time_s"}

EXPERIMENTS = ("repeatability", "comparison", "precision", "trajectory", "interference")

# Section 4: "the minimal success rate is 86.7% (26 out of 30 trials)".
PAPER_LOWEST_RATE = 26.0 / 30.0

COLORS = {"coordinated": "tab:blue", "independent": "tab:orange"}


# ---------------------------------------------------------------------------------------
# Inputs.


def read_trials(path):
    """trials.csv as {column: numpy array} (text columns as lists of str), plus "line"."""
    def check_row(values, line_no):
        for c in TRIALS_COLUMNS:
            if c in TRIALS_TEXT_COLUMNS:
                continue
            value = values[c]
            if math.isinf(value) or (math.isnan(value) and c not in TRIALS_NAN_COLUMNS):
                raise InputError("%s: line %d: column %s: not finite: '%s'"
                                 % (path, line_no, c, value))
            if c in TRIALS_FLAG_COLUMNS and value not in (0.0, 1.0):
                raise InputError("%s: line %d: column %s: must be 0 or 1: '%s'"
                                 % (path, line_no, c, value))
        if values["mode"] not in COLORS:
            raise InputError("%s: line %d: column mode: must be coordinated or independent: "
                             "'%s'" % (path, line_no, values["mode"]))

    out, lines = plot_run.read_table(path, TRIALS_COLUMNS, TRIALS_TEXT_COLUMNS, check_row)
    out["line"] = lines
    return out


def read_json(path):
    if not os.path.isfile(path):
        raise InputError("%s: missing" % path)
    try:
        with open(path, encoding="utf-8") as f:
            value = json.load(f)
    except (OSError, UnicodeDecodeError, ValueError) as e:
        raise InputError("%s: not valid JSON: %s" % (path, str(e).splitlines()[0]))
    if not isinstance(value, dict):
        raise InputError("%s: not a JSON object" % path)
    return value


def is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool) and \
        math.isfinite(value)


class Fields:
    """Checked access to the fields of a summary.json object; errors name file and key."""

    def __init__(self, path, obj, prefix=""):
        self.path, self.obj, self.prefix = path, obj, prefix

    def fail(self, key, what):
        raise InputError("%s: %s%s: %s" % (self.path, self.prefix, key, what))

    def number(self, key, low=None, high=None, optional=False, nullable=False):
        if key not in self.obj:
            if optional:
                return None
            self.fail(key, "missing")
        value = self.obj[key]
        if value is None and nullable:
            return None
        if not is_number(value):
            self.fail(key, "must be a number" + (" or null" if nullable else ""))
        if (low is not None and value < low) or (high is not None and value > high):
            self.fail(key, "%g is outside [%s, %s]" % (value, "-inf" if low is None else
                                                       "%g" % low,
                                                       "inf" if high is None else "%g" % high))
        return float(value)

    def integer(self, key, low=0):
        value = self.number(key, low=low)
        if value != int(value):
            self.fail(key, "must be an integer")
        return int(value)

    def string(self, key):
        value = self.obj.get(key)
        if not isinstance(value, str) or not value:
            self.fail(key, "must be a non-empty string")
        return value

    def objects(self, key):
        """A non-empty list of objects, each as a Fields."""
        value = self.obj.get(key)
        if not isinstance(value, list) or not value:
            self.fail(key, "must be a non-empty list")
        out = []
        for i, item in enumerate(value):
            if not isinstance(item, dict):
                self.fail("%s[%d]" % (key, i), "must be an object")
            out.append(Fields(self.path, item, "%s%s[%d]." % (self.prefix, key, i)))
        return out

    def obj_field(self, key, optional=False):
        if key not in self.obj and optional:
            return None
        value = self.obj.get(key)
        if not isinstance(value, dict):
            self.fail(key, "must be an object")
        return Fields(self.path, value, "%s%s." % (self.prefix, key))


def run_dir_of(exp_dir, fields, key):
    """DIR/<fields[key]>, which must be a directory."""
    rel = fields.string(key)
    run_dir = os.path.join(exp_dir, rel)
    if not os.path.isdir(run_dir):
        fields.fail(key, "%s: not a directory" % run_dir)
    return run_dir


# ---------------------------------------------------------------------------------------
# Figures.


def save(fig, path):
    plot_run.save(fig, path)


def no_value_marker(ax, x, y, label=None):
    ax.plot([x], [y], "x", color="tab:red", ms=7, mew=1.5, zorder=5, clip_on=False,
            label=label)


def plot_repeatability(grades, path):
    d = np.array([g["distance_m"] for g in grades])
    rate = np.array([g["rate"] for g in grades])
    low = np.array([g["wilson_low"] for g in grades])
    high = np.array([g["wilson_high"] for g in grades])
    # Error bars must not be negative when a writer rounds rate and bounds differently.
    yerr = np.vstack([np.maximum(rate - low, 0.0), np.maximum(high - rate, 0.0)])
    n_total = sum(g["trials"] for g in grades)

    fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(6.4, 6.0),
                                   gridspec_kw={"height_ratios": [3, 2]})
    ax1.errorbar(d, rate, yerr=yerr, fmt="o-", color="tab:blue", lw=1.4, ms=5, capsize=4,
                 elinewidth=1.0, label="one-time success rate (95 % Wilson interval)")
    ax1.axhline(PAPER_LOWEST_RATE, color="tab:red", ls="--", lw=1.0,
                label="paper's lowest rate 86.7 % (26/30)")
    for g in grades:
        ax1.annotate("%d/%d" % (g["successes"], g["trials"]), (g["distance_m"], g["rate"]),
                     textcoords="offset points", xytext=(5, 4), ha="left", fontsize=7,
                     color="0.3")
    ax1.set_ylim(0.0, 1.05)
    ax1.set_ylabel("success rate")
    ax1.legend(loc="best", fontsize=8, framealpha=0.85)
    ax1.grid(True, lw=0.4, alpha=0.5)
    ax1.set_title("repeatability: %d grades, %d trials" % (len(grades), n_total), fontsize=10)

    width = 0.6 * (float(np.min(np.diff(np.sort(d)))) if len(d) > 1 else 0.3)
    times = [g["mean_time_s"] for g in grades]
    have = [t is not None for t in times]
    ax2.bar([x for x, h in zip(d, have) if h], [t for t in times if t is not None],
            width=width, color="tab:blue", alpha=0.75, label="mean time of the successes")
    missing = [x for x, h in zip(d, have) if not h]
    for i, x in enumerate(missing):
        no_value_marker(ax2, x, 0.0, label="no success" if i == 0 else None)
    ax2.set_ylabel("mean docking time (s)")
    ax2.set_xlabel("mother-child distance dmc (m)")
    ax2.set_xticks(d)
    ax2.set_xticklabels(["%g" % x for x in d])
    ax2.set_ylim(bottom=0.0)
    ax2.legend(loc="upper left", fontsize=8, framealpha=0.85)
    ax2.grid(True, axis="y", lw=0.4, alpha=0.5)
    fig.tight_layout()
    save(fig, path)


def plot_comparison_times(locations, path):
    loc = np.array([g["location"] for g in locations])
    width = 0.38
    fig, ax = plt.subplots(figsize=(6.8, 4.2))
    top = max([v for g in locations for v in (g["coordinated_mean_time_s"],
                                              g["independent_mean_time_s"])
               if v is not None] + [1.0])
    no_success_labelled = False
    for offset, mode in ((-width / 2, "coordinated"), (width / 2, "independent")):
        xs, ys = [], []
        for g in locations:
            x = g["location"] + offset
            t = g[mode + "_mean_time_s"]
            if t is None:
                no_value_marker(ax, x, 0.0,
                                label=None if no_success_labelled else "no success")
                no_success_labelled = True
            else:
                xs.append(x)
                ys.append(t)
            ax.annotate("%d/%d" % (g[mode + "_successes"], g["trials"]),
                        (x, t if t is not None else 0.0), textcoords="offset points",
                        xytext=(0, 3 if t is not None else 7), ha="center", fontsize=6,
                        color="0.3")
        ax.bar(xs, ys, width=width, color=COLORS[mode], label=mode + " docking")
    ax.set_xticks(loc)
    ax.set_xticklabels(["%g" % x for x in loc])
    ax.set_xlabel("departure location")
    ax.set_ylabel("mean docking time (s)")
    ax.set_ylim(0.0, top * 1.15)
    ax.legend(loc="upper left", fontsize=8, framealpha=0.85)
    ax.grid(True, axis="y", lw=0.4, alpha=0.5)
    ax.set_title("average docking time per departure location (labels: successes/trials)",
                 fontsize=10)
    fig.tight_layout()
    save(fig, path)


def plot_comparison_trajectories(runs, path):
    """runs: [(mode, load_run() result)], coordinated first."""
    world = runs[0][1]["world"]
    parts = plot_run.mother_outlines(world)
    fig, ax = plt.subplots(figsize=(6.4, 5.6))
    first = runs[0][1]["trajectory"]
    plot_run.draw_mother(ax, parts, first["mother_yaw_rad"][0],
                         dict(color="0.35", ls="-", lw=1.2))
    handles = [Line2D([], [], color="0.35", lw=1.2, label="mother at start")]
    for mode, run in runs:
        traj = run["trajectory"]
        t, x, y = traj["t_s"], traj["child_x_m"], traj["child_y_m"]
        color = COLORS[mode]
        jumps = plot_run.split_at_jumps(x, y, t)
        bounds = [0] + jumps + [len(x)]
        for a, b in zip(bounds[:-1], bounds[1:]):
            ax.plot(x[a:b], y[a:b], color=color, lw=1.6)
        ax.plot(x[0], y[0], "o", color=color, ms=7, zorder=5)
        ax.plot(x[-1], y[-1], "s", color=color, ms=6, zorder=5)
        path_m = float(np.sum(np.hypot(np.diff(x), np.diff(y)))) if len(x) > 1 else 0.0
        label = "%s (%.2f m" % (mode, path_m)
        summary = run["summary"]
        if is_number(summary.get("time_s")):
            label += ", %.1f s" % summary["time_s"]
        if "success" in summary and not summary["success"]:
            label += ", failed"
        handles.append(Line2D([], [], color=color, lw=1.6, label=label + ")"))
    if any(abs(r["trajectory"]["mother_yaw_rad"][-1] - first["mother_yaw_rad"][0]) > 1e-3
           for _, r in runs):
        for mode, run in runs:
            yaw_end = run["trajectory"]["mother_yaw_rad"][-1]
            if abs(yaw_end - first["mother_yaw_rad"][0]) > 1e-3:
                plot_run.draw_mother(ax, parts, yaw_end,
                                     dict(color=COLORS[mode], ls="--", lw=0.9))
                handles.append(Line2D([], [], color=COLORS[mode], ls="--", lw=0.9,
                                      label="mother at end (%s)" % mode))
    handles += [Line2D([], [], marker="o", color="0.3", ls="", label="start"),
                Line2D([], [], marker="s", color="0.3", ls="", label="end")]
    ax.legend(handles=handles, loc="best", fontsize=8, framealpha=0.85)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.grid(True, lw=0.4, alpha=0.5)
    ax.set_title("coordinated and independent docking from the same start", fontsize=10)
    fig.tight_layout()
    save(fig, path)


def plot_precision(trials, bounds, path):
    entered = trials["entered_directed"] > 0.5
    n = int(np.sum(entered))
    fig, axes = plt.subplots(1, 2, figsize=(8.0, 3.8))
    for ax, column, key, unit, label in (
            (axes[0], "final_dxe_cm", "dxe_cm", "cm", "dxe"),
            (axes[1], "final_dalpha_deg", "dalpha_deg", "deg", "dalpha")):
        values = trials[column][entered]
        bound = bounds[key]
        extent = max(1.25 * bound, 1.15 * float(np.max(np.abs(values))) if n else 0.0)
        edges = np.linspace(-extent, extent, 25)
        counts, _, _ = ax.hist(values, bins=edges, color="tab:blue", alpha=0.8,
                               edgecolor="white", lw=0.5)
        ax.set_ylim(0.0, max(float(np.max(counts)), 1.0) * 1.3)  # room for the legend
        for sign in (-1.0, 1.0):
            ax.axvline(sign * bound, color="tab:red", ls="--", lw=1.0,
                       label="bound \u00b1%g %s" % (bound, unit) if sign > 0 else None)
        ax.set_xlim(-extent, extent)
        ax.set_xlabel("final %s (%s)" % (label, unit))
        ax.yaxis.set_major_locator(matplotlib.ticker.MaxNLocator(integer=True))
        ax.grid(True, axis="y", lw=0.4, alpha=0.5)
        ax.legend(loc="upper left", fontsize=7, framealpha=0.85)
        if n:
            inside = int(np.sum(np.abs(values) <= bound))
            ax.set_title("%s: %.1f %% inside (%d/%d)" % (label, 100.0 * inside / n, inside, n),
                         fontsize=10)
        else:
            ax.set_title("%s: no trial entered directed" % label, fontsize=10)
    axes[0].set_ylabel("trials")
    note = "precision of the directed entry: %d of %d trials entered directed" % (
        n, len(entered))
    if bounds.get("eq8_lhs_cm") is not None and bounds.get("eq8_rhs_cm") is not None:
        note += "\neq. 8 at the bounds: be cos|dalpha|/2 = %.3f cm %s |dxe| + bc/2 = %.3f cm" % (
            bounds["eq8_lhs_cm"], ">" if bounds["eq8_lhs_cm"] > bounds["eq8_rhs_cm"] else "<=",
            bounds["eq8_rhs_cm"])
    fig.suptitle(note, fontsize=9)
    fig.tight_layout()
    save(fig, path)


# ---------------------------------------------------------------------------------------
# Experiments.


def do_repeatability(exp_dir, summary, trials):
    grades = []
    for g in summary.objects("grades"):
        trials_n = g.integer("trials")
        successes = g.integer("successes")
        if successes > trials_n:
            g.fail("successes", "%d exceeds trials (%d)" % (successes, trials_n))
        grades.append({
            "distance_m": g.number("distance_m", low=0.0),
            "trials": trials_n,
            "successes": successes,
            "rate": g.number("rate", 0.0, 1.0),
            "wilson_low": g.number("wilson_low", 0.0, 1.0),
            "wilson_high": g.number("wilson_high", 0.0, 1.0),
            "mean_time_s": g.number("mean_time_s", low=0.0, nullable=True),
        })
    grades.sort(key=lambda g: g["distance_m"])
    return [lambda: plot_repeatability(grades, os.path.join(exp_dir, "repeatability.png"))]


def do_comparison(exp_dir, summary, trials):
    locations = []
    for g in summary.objects("locations"):
        trials_n = g.integer("trials")
        entry = {"location": g.number("location"), "trials": trials_n}
        for mode in ("coordinated", "independent"):
            s = g.integer(mode + "_successes")
            if s > trials_n:
                g.fail(mode + "_successes", "%d exceeds trials (%d)" % (s, trials_n))
            entry[mode + "_successes"] = s
            entry[mode + "_mean_time_s"] = g.number(mode + "_mean_time_s", low=0.0,
                                                    nullable=True)
        locations.append(entry)
    locations.sort(key=lambda g: g["location"])
    jobs = [lambda: plot_comparison_times(locations,
                                          os.path.join(exp_dir, "comparison_times.png"))]
    runs_field = summary.obj_field("trajectory_runs", optional=True)
    if runs_field is None:
        print("%s: summary.json has no trajectory_runs: comparison_trajectories.png not "
              "written" % PROG)
        return jobs
    runs = [(mode, plot_run.load_run(run_dir_of(exp_dir, runs_field, mode)))
            for mode in ("coordinated", "independent")]
    jobs.append(lambda: plot_comparison_trajectories(
        runs, os.path.join(exp_dir, "comparison_trajectories.png")))
    return jobs


def do_precision(exp_dir, summary, trials):
    b = summary.obj_field("bounds")
    bounds = {"dxe_cm": b.number("dxe_cm", low=1e-12), "dalpha_deg": b.number(
        "dalpha_deg", low=1e-12), "eq8_lhs_cm": b.number("eq8_lhs_cm", optional=True,
                                                         nullable=True),
              "eq8_rhs_cm": b.number("eq8_rhs_cm", optional=True, nullable=True)}
    for column in ("final_dxe_cm", "final_dalpha_deg"):
        bad = (trials["entered_directed"] > 0.5) & ~np.isfinite(trials[column])
        if np.any(bad):
            line = trials["line"][int(np.argmax(bad))]
            raise InputError("%s: line %d: column %s: not a number although entered_directed "
                             "is 1" % (os.path.join(exp_dir, "trials.csv"), line, column))
    return [lambda: plot_precision(trials, bounds, os.path.join(exp_dir, "precision.png"))]


def do_run(exp_dir, summary, trials):
    run = plot_run.load_run(run_dir_of(exp_dir, summary, "run"))
    return [lambda: plot_run.write_plots(run, exp_dir)]


HANDLERS = {
    "repeatability": do_repeatability,
    "comparison": do_comparison,
    "precision": do_precision,
    "trajectory": do_run,
    "interference": do_run,
}


def shard_is_empty(path):
    """True when trials.csv holds its header and no row."""
    try:
        with open(path, encoding="utf-8") as f:
            return sum(1 for line in f if line.strip()) <= 1
    except OSError:
        return False


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        sys.stderr.write("usage: %s DIR\n" % PROG)
        return 2
    exp_dir = argv[1]
    if not os.path.isdir(exp_dir):
        sys.stderr.write("%s: %s: not a directory\n" % (PROG, exp_dir))
        return 1
    try:
        summary_path = os.path.join(exp_dir, "summary.json")
        summary = Fields(summary_path, read_json(summary_path))
        experiment = summary.obj.get("experiment")
        if experiment not in HANDLERS:
            summary.fail("experiment", "must be one of %s, not %s"
                         % (", ".join(EXPERIMENTS), json.dumps(experiment)))
        trials_path = os.path.join(exp_dir, "trials.csv")
        if summary.obj.get("shard") and shard_is_empty(trials_path):
            # A shard of more shards than trials: nothing to plot, and nothing wrong.
            sys.stderr.write("%s: %s: a shard with no trials, nothing to plot\n"
                             % (PROG, trials_path))
            return 0
        trials = read_trials(trials_path)
        # Every input is read and checked before the first PNG is written.
        jobs = HANDLERS[experiment](exp_dir, summary, trials)
    except InputError as e:
        sys.stderr.write("%s: %s\n" % (PROG, e))
        return 1

    # Matplotlib's own defaults, whatever a matplotlibrc says, so the output is the same.
    matplotlib.rcdefaults()
    for job in jobs:
        job()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
