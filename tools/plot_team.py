#!/usr/bin/python3
"""Plots one team mission (mdock team --out DIR).

Usage: /usr/bin/python3 tools/plot_team.py RUN_DIR

Reads RUN_DIR/trajectory.csv and states.csv (mdock team --out) and writes into RUN_DIR:
  trajectories.png  every child's path, top-down in W, with the mother at start and end
  gantt.png         every robot's task state over time (the mother's station on top)
or, for mdock experiment team --out (trials.csv and summary.json):
  team_experiment.png  children stowed per N (Wilson intervals), mission time vs baseline

Needs only matplotlib and numpy (Debian's python3-matplotlib). A missing or malformed input
stops the script with one line on stderr naming the file, and exit status 1.
"""

import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_run  # noqa: E402  (its geometry, its figure conventions)
from plot_run import np, plt  # noqa: E402

PROG = "plot_team.py"
TRAJECTORY_COLUMNS = ["t_s", "id", "x_m", "y_m", "yaw_rad", "mother_yaw_rad", "v_mps",
                      "omega_radps", "on_floor"]
STATE_COLUMNS = ["t_s", "id", "state"]
COLOURS = ["tab:orange", "tab:blue", "tab:green", "tab:red", "tab:purple", "tab:brown",
           "tab:pink", "tab:olive"]
# The gantt's outcomes in fixed colours, success green and failure red, and the other
# states from a palette without either, so that a mission's end reads as what it was.
OUTCOME_COLOURS = {
    "docked": "#98df8a", "stowed": "#2ca02c", "deployed": "#2ca02c", "done": "#2ca02c",
    "holding": "#98df8a", "undocked": "#98df8a", "failed": "#d62728",
}
GREEN_OR_RED = {4, 5, 6, 7}  # tab20's greens and reds


class InputError(Exception):
    pass


def read_rows(path, columns):
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            header = next(reader, None)
            if header != columns:
                raise InputError("%s: expected the header %s" % (path, ",".join(columns)))
            return [row for row in reader]
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise InputError("%s: %s" % (path, e))


def number(path, row, i):
    try:
        return float(row[i])
    except (ValueError, IndexError):
        raise InputError("%s: '%s' is not a number" % (path, ",".join(row)))


def plot_trajectories(run_dir):
    path = os.path.join(run_dir, "trajectory.csv")
    rows = read_rows(path, TRAJECTORY_COLUMNS)
    if not rows:
        raise InputError("%s: no rows" % path)
    by_id = {}
    mother_yaw = []
    for row in rows:
        values = [number(path, row, i) for i in range(len(TRAJECTORY_COLUMNS))]
        by_id.setdefault(int(values[1]), []).append(values)
        mother_yaw.append(values[5])
    fig, ax = plt.subplots(figsize=(6.4, 5.6))
    parts = plot_run.mother_outlines(dict(plot_run.DEFAULT_WORLD))
    plot_run.draw_mother(ax, parts, mother_yaw[0], dict(color="0.55", ls="--", lw=1.0))
    plot_run.draw_mother(ax, parts, mother_yaw[-1], dict(color="0.15", ls="-", lw=1.2))
    for k, (child_id, values) in enumerate(sorted(by_id.items())):
        v = np.array([r for r in values if r[8] > 0.5])
        if len(v) == 0:
            continue
        colour = COLOURS[k % len(COLOURS)]
        ax.plot(v[:, 2], v[:, 3], color=colour, lw=1.2, label="child %d" % child_id)
        ax.plot(v[0, 2], v[0, 3], "o", color=colour, ms=5)
        ax.plot(v[-1, 2], v[-1, 3], "s", color=colour, ms=4)
    ax.set_aspect("equal")
    ax.set_xlabel("x_W (m)")
    ax.set_ylabel("y_W (m)")
    ax.set_title("Team mission: every child's path (o start, s end)")
    ax.legend(loc="best", fontsize=8)
    ax.grid(True, lw=0.3)
    plot_run.save(fig, os.path.join(run_dir, "trajectories.png"))
    return max(number(path, r, 0) for r in rows)


def plot_gantt(run_dir, end_s):
    fig, _ = gantt_figure(run_dir, end_s)
    plot_run.save(fig, os.path.join(run_dir, "gantt.png"))


def state_colours(names):
    """{state name: colour}: OUTCOME_COLOURS's, the others from tab20 (no green, no red)."""
    palette = [plt.get_cmap("tab20")(i) for i in range(20) if i not in GREEN_OR_RED] + \
        [plt.get_cmap("tab20b")(i) for i in range(20)]
    others = [n for n in names if n not in OUTCOME_COLOURS]
    colour_of = {name: palette[i % len(palette)] for i, name in enumerate(others)}
    colour_of.update({n: OUTCOME_COLOURS[n] for n in names if n in OUTCOME_COLOURS})
    return colour_of


def gantt_figure(run_dir, end_s):
    """The figure of gantt.png and its {state name: colour}."""
    path = os.path.join(run_dir, "states.csv")
    rows = read_rows(path, STATE_COLUMNS)
    lanes = {}
    for row in rows:
        t = number(path, row, 0)
        lanes.setdefault(int(number(path, row, 1)), []).append((t, row[2]))
    # "serving 2: aligning" is coloured as aligning and labelled with the child it serves.
    def kind(state):
        return state.split(": ", 1)[1] if ": " in state else state

    names = sorted({kind(s) for lane in lanes.values() for _, s in lane})
    colour_of = state_colours(names)
    fig, ax = plt.subplots(figsize=(9.0, 1.2 + 0.6 * len(lanes)))
    order = sorted(lanes)
    for y, robot in enumerate(reversed(order)):
        lane = lanes[robot]
        for i, (t0, state) in enumerate(lane):
            t1 = lane[i + 1][0] if i + 1 < len(lane) else end_s
            if t1 > t0:
                ax.broken_barh([(t0, t1 - t0)], (y - 0.35, 0.7), color=colour_of[kind(state)])
                if state.startswith("serving ") and t1 - t0 > 1.5:
                    ax.text((t0 + t1) / 2.0, y, state.split(":")[0].split(" ")[1], ha="center",
                            va="center", fontsize=6)
    ax.set_yticks(range(len(order)))
    ax.set_yticklabels(["mother" if r == 0 else "child %d" % r for r in reversed(order)])
    ax.set_xlabel("t (s)")
    ax.set_title("Task states over time")
    handles = [plt.Rectangle((0, 0), 1, 1, color=colour_of[n]) for n in names]
    ax.legend(handles, names, fontsize=6, ncol=3, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    return fig, colour_of


def plot_experiment(run_dir):
    """mdock experiment team's summary.json: children stowed and mission times per N."""
    import json
    path = os.path.join(run_dir, "summary.json")
    try:
        with open(path, encoding="utf-8") as f:
            summary = json.load(f)
        sizes = summary["sizes"]
        n = [z["children"] for z in sizes]
        rate = [100.0 * z["team"]["child_rate"] for z in sizes]
        low = [100.0 * z["team"]["wilson_low"] for z in sizes]
        high = [100.0 * z["team"]["wilson_high"] for z in sizes]
        team_s = [z["team_mean_time_s"] for z in sizes]
        base_s = [z["baseline_mean_time_s"] for z in sizes]
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise InputError("%s: not a team experiment summary (%s)" % (path, e))
    fig, (a, b) = plt.subplots(1, 2, figsize=(9.0, 3.6))
    x = np.arange(len(n))
    a.bar(x, rate, color="tab:green")
    yerr = np.maximum(0.0, [np.array(rate) - np.array(low), np.array(high) - np.array(rate)])
    a.errorbar(x, rate, yerr=yerr,
               fmt="none", color="k", capsize=4)
    a.set_xticks(x)
    a.set_xticklabels(["N = %d" % k for k in n])
    a.set_ylim(min(80.0, min(low) - 2.0), 100.5)
    a.set_ylabel("children stowed (%, 95 % Wilson)")
    a.set_title("Team: success per child")
    a.grid(True, axis="y", lw=0.3)
    b.bar(x - 0.2, team_s, 0.4, label="team (queue)", color="tab:blue")
    b.bar(x + 0.2, base_s, 0.4, label="one after another", color="tab:gray")
    b.set_xticks(x)
    b.set_xticklabels(["N = %d" % k for k in n])
    b.set_ylabel("mean mission time (s), missions both done")
    b.set_title("Mission time against the baseline")
    b.legend(fontsize=8)
    b.grid(True, axis="y", lw=0.3)
    fig.tight_layout()
    plot_run.save(fig, os.path.join(run_dir, "team_experiment.png"))


def main(argv):
    if len(argv) != 2:
        sys.stderr.write("usage: %s RUN_DIR\n" % PROG)
        return 2
    try:
        if not os.path.exists(os.path.join(argv[1], "trajectory.csv")) and \
                os.path.exists(os.path.join(argv[1], "trials.csv")):
            plot_experiment(argv[1])
            return 0
        end_s = plot_trajectories(argv[1])
        plot_gantt(argv[1], end_s)
    except InputError as e:
        sys.stderr.write("%s: %s\n" % (PROG, e))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
