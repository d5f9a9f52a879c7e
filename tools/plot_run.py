#!/usr/bin/python3
"""Plots one simulated docking run as the paper's figures.

Usage: /usr/bin/python3 tools/plot_run.py RUN_DIR

Reads RUN_DIR/trajectory.csv, features.csv, states.csv (and summary.json when present) and
writes into RUN_DIR:
  trajectory.png  the docking trajectory, top-down in W (Fig. 11(a), 13(a))
  features.png    u* = uh/W, s* = su/W and kh over time, measured and modelled (Fig. 11(b));
                  kh labelled raw (the detector's image slope) or roll-corrected (what the
                  child acts on and sends), as summary.json's features_kh says
  states.png      the task states over time: Fig. 14's c_state 1-4 and m_state 1-3, carried
                  on along the success path (c_code, m_code: docked, lifting, holding, ...)
                  with the time docked shaded

Needs only matplotlib and numpy (Debian's python3-matplotlib). The PNGs carry no
timestamp or version, so the same run gives the same bytes. A missing or malformed input
stops the script with one line on stderr naming the file, and exit status 1.
"""

import csv
import json
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.patches
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    import numpy as np
except ImportError as e:  # pragma: no cover - depends on the interpreter
    sys.exit("plot_run.py: %s (run with Debian's /usr/bin/python3, python3-matplotlib)" % e)

PROG = "plot_run.py"

TRAJECTORY_COLUMNS = [
    "t_s", "child_x_m", "child_y_m", "child_yaw_rad", "mother_yaw_rad", "child_v_mps",
    "child_omega_radps", "mother_omega_radps", "platform_raised",
]
FEATURES_COLUMNS = [
    "t_s", "frame", "found", "uh_px", "vh_px", "kh", "su_px", "ng", "fit_rms_px",
    "true_alpha_rad", "true_xe_m", "true_ye_m", "model_in_view", "model_uh_px",
    "model_vh_px", "model_kh", "model_su_px",
]
STATES_COLUMNS = ["t_s", "child_state", "mother_state", "c_state", "m_state"]
STATES_TEXT_COLUMNS = {"child_state", "mother_state"}
# states.csv's codes past Fig. 14's (run_outputs.hpp); derived from the state names when a
# file has no such columns.
STATES_CODE_COLUMNS = ["c_code", "m_code"]

# world.hpp's defaults, used when summary.json is absent or lacks a key.
DEFAULT_WORLD = {
    "body_length_m": 0.60,
    "body_width_m": 0.50,
    "station_depth_m": 0.26,
    "entrance_width_m": 0.19,
    "wall_thickness_m": 0.02,
    "child_length_m": 0.20,
    "child_width_m": 0.17,
}
DEFAULT_IMAGE_WIDTH_PX = 640

# Index = c_code / m_code; 1-4 and 1-3 are Fig. 14's c_state and m_state.
C_STATE_NAMES = ["other", "linking", "approaching", "matching", "directed", "docked",
                 "undocking", "undocked"]
M_STATE_NAMES = ["other", "linking", "aligning", "directing", "lifting", "holding",
                 "lowering", "idle"]
C_DOCKED_CODE = 5  # c_code of docked: on the platform, raised
# kh's label by summary.json's features_kh (absent: raw, as `simulate --out` records it).
KH_LABELS = {"raw": "kh (raw, image)", "roll_corrected": "kh (roll-corrected)"}

# PNG metadata: no 'Software' (matplotlib's version) so the bytes depend on the data only.
PNG_METADATA = {"Software": None}
DPI = 120


class InputError(Exception):
    """A missing or malformed input file; str() is the one-line message."""


def read_table(path, columns, text_columns=(), check_row=None):
    """Returns ({column: numpy array} (text columns as lists of str), [line numbers]).

    The header must hold every column (in any order; extra columns are ignored), every row
    as many fields as the header, and every non-text field a number. check_row(values,
    line_no), if given, may raise InputError for a row's values ({column: value}).
    """
    if not os.path.isfile(path):
        raise InputError("%s: missing" % path)
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise InputError("%s: cannot read: %s" % (path, e))
    if not rows or not any(field.strip() for field in rows[0]):
        raise InputError("%s: empty (no header row)" % path)
    header = [h.strip() for h in rows[0]]
    missing = [c for c in columns if c not in header]
    if missing:
        raise InputError("%s: header lacks column(s) %s" % (path, ", ".join(missing)))
    index = {c: header.index(c) for c in columns}
    data = {c: [] for c in columns}
    lines = []
    line_no = 1
    for row in rows[1:]:
        line_no += 1
        if not row or (len(row) == 1 and not row[0].strip()):
            continue  # blank line, e.g. at the end
        if len(row) != len(header):
            raise InputError("%s: line %d: %d fields, the header has %d"
                             % (path, line_no, len(row), len(header)))
        values = {}
        for c in columns:
            field = row[index[c]].strip()
            if c in text_columns:
                values[c] = field
                continue
            try:
                values[c] = float(field)
            except ValueError:
                raise InputError("%s: line %d: column %s: not a number: '%s'"
                                 % (path, line_no, c, field))
        if check_row is not None:
            check_row(values, line_no)
        for c in columns:
            data[c].append(values[c])
        lines.append(line_no)
    if not lines:
        raise InputError("%s: no data rows" % path)
    out = {}
    for c in columns:
        out[c] = data[c] if c in text_columns else np.asarray(data[c], dtype=float)
    return out, lines


def read_csv(path, columns, text_columns=()):
    """A run's CSV (read_table), with t_s finite and never going back in time."""
    out, _ = read_table(path, columns, text_columns)
    t = out["t_s"]
    if not np.all(np.isfinite(t)):
        raise InputError("%s: column t_s: not finite" % path)
    if np.any(np.diff(t) < 0):
        bad = int(np.argmax(np.diff(t) < 0)) + 3  # header is line 1, first row line 2
        raise InputError("%s: line %d: t_s goes back in time" % (path, bad))
    return out


def optional_columns(path, columns):
    """The columns of path's header (already checked by read_csv) among columns."""
    with open(path, newline="", encoding="utf-8") as f:
        header = [h.strip() for h in next(csv.reader(f), [])]
    return [c for c in columns if c in header]


def state_codes(states, path):
    """c_code and m_code: states.csv's own, else from the state names (older files)."""
    present = optional_columns(path, STATES_CODE_COLUMNS)
    if present == STATES_CODE_COLUMNS:
        codes = read_csv(path, ["t_s"] + STATES_CODE_COLUMNS)
        for c, names in zip(STATES_CODE_COLUMNS, (C_STATE_NAMES, M_STATE_NAMES)):
            v = codes[c]
            if np.any((v != np.round(v)) | (v < 0) | (v >= len(names))):
                raise InputError("%s: column %s: not a code 0..%d" % (path, c, len(names) - 1))
            states[c] = v
        return
    for c, text, names in (("c_code", "child_state", C_STATE_NAMES),
                           ("m_code", "mother_state", M_STATE_NAMES)):
        states[c] = np.array([names.index(n) if n in names else 0 for n in states[text]],
                             dtype=float)


def read_summary(run_dir):
    """World geometry and the image width, from summary.json when it is there."""
    path = os.path.join(run_dir, "summary.json")
    world = dict(DEFAULT_WORLD)
    image_width_px = DEFAULT_IMAGE_WIDTH_PX
    summary = {}
    if not os.path.exists(path):
        return world, image_width_px, summary
    try:
        with open(path, encoding="utf-8") as f:
            summary = json.load(f)
    except (OSError, UnicodeDecodeError, ValueError) as e:
        raise InputError("%s: not valid JSON: %s" % (path, str(e).splitlines()[0]))
    if not isinstance(summary, dict):
        raise InputError("%s: not a JSON object" % path)
    given = summary.get("world", {})
    if not isinstance(given, dict):
        raise InputError("%s: 'world' is not an object" % path)
    for key in DEFAULT_WORLD:
        if key in given:
            value = given[key]
            if not isinstance(value, (int, float)) or isinstance(value, bool) or \
                    not math.isfinite(value) or value <= 0:
                raise InputError("%s: world.%s: must be a positive number" % (path, key))
            world[key] = float(value)
    camera = summary.get("camera", {})
    if isinstance(camera, dict) and "width_px" in camera:
        value = camera["width_px"]
        if not isinstance(value, (int, float)) or isinstance(value, bool) or value <= 0:
            raise InputError("%s: camera.width_px: must be a positive number" % path)
        image_width_px = float(value)
    return world, image_width_px, summary


# ---------------------------------------------------------------------------------------
# Geometry (world.hpp's frames: M +x forward, the station sticks out behind, along -x).


def rectangle(cx, cy, length, width):
    """Footprint corners of an axis-aligned box centred at (cx, cy), closed."""
    hx, hy = length / 2.0, width / 2.0
    return np.array([[cx - hx, cy - hy], [cx + hx, cy - hy], [cx + hx, cy + hy],
                     [cx - hx, cy + hy], [cx - hx, cy - hy]])


def transform(points, x, y, yaw):
    c, s = math.cos(yaw), math.sin(yaw)
    rot = np.array([[c, -s], [s, c]])
    return points @ rot.T + np.array([x, y])


def mother_outlines(world):
    """Body, the two walls and the platform in M, as BuildMotherParts makes them."""
    rear_x = -world["body_length_m"] / 2.0
    depth = world["station_depth_m"]
    wall_x = rear_x - depth / 2.0
    wall_y = world["entrance_width_m"] / 2.0 + world["wall_thickness_m"] / 2.0
    return {
        "body": rectangle(0.0, 0.0, world["body_length_m"], world["body_width_m"]),
        "left_wall": rectangle(wall_x, wall_y, depth, world["wall_thickness_m"]),
        "right_wall": rectangle(wall_x, -wall_y, depth, world["wall_thickness_m"]),
        "platform": rectangle(wall_x, 0.0, depth, world["entrance_width_m"]),
    }


def split_at_jumps(x, y, t):
    """Indices where the child jumps (moved by hand, Fig. 13): a step far beyond its speed."""
    if len(x) < 3:
        return []
    step = np.hypot(np.diff(x), np.diff(y))
    dt = np.maximum(np.diff(t), 1e-9)
    # 1 m/s is over three times the child's top speed; 5 cm ignores sampling noise.
    return [int(i) + 1 for i in np.nonzero((step > 0.05) & (step / dt > 1.0))[0]]


# ---------------------------------------------------------------------------------------
# Figures.


def save(fig, path):
    fig.savefig(path, dpi=DPI, metadata=PNG_METADATA)
    plt.close(fig)


def draw_mother(ax, parts, yaw_m, style):
    """The mother's body and station walls (style), and her platform dotted, at yaw_m."""
    for name in ("body", "left_wall", "right_wall"):
        p = transform(parts[name], 0.0, 0.0, yaw_m)
        ax.plot(p[:, 0], p[:, 1], **style)
    p = transform(parts["platform"], 0.0, 0.0, yaw_m)
    ax.plot(p[:, 0], p[:, 1], color=style["color"], ls=":", lw=0.8)


def plot_trajectory(traj, world, summary, path):
    t = traj["t_s"]
    x, y = traj["child_x_m"], traj["child_y_m"]
    yaw, mother_yaw = traj["child_yaw_rad"], traj["mother_yaw_rad"]

    fig, ax = plt.subplots(figsize=(6.4, 5.6))
    parts = mother_outlines(world)
    for yaw_m, style, label in ((mother_yaw[0], dict(color="0.55", ls="--", lw=1.0),
                                 "mother at start"),
                                (mother_yaw[-1], dict(color="k", ls="-", lw=1.3),
                                 "mother at end")):
        draw_mother(ax, parts, yaw_m, style)
    # The entry direction at the end: from the benchmark out through the entrance.
    rear_x = -world["body_length_m"] / 2.0
    entry = transform(np.array([[rear_x, 0.0], [rear_x - world["station_depth_m"] - 0.25, 0.0]]),
                      0.0, 0.0, mother_yaw[-1])
    ax.annotate("", xy=entry[1], xytext=entry[0],
                arrowprops=dict(arrowstyle="->", color="0.3", lw=0.8))

    # The path, broken where the child was moved by hand.
    jumps = split_at_jumps(x, y, t)
    bounds = [0] + jumps + [len(x)]
    for a, b in zip(bounds[:-1], bounds[1:]):
        ax.plot(x[a:b], y[a:b], color="tab:blue", lw=1.6)
    for j in jumps:
        ax.plot([x[j - 1], x[j]], [y[j - 1], y[j]], color="tab:blue", lw=0.8, ls=":")
        ax.annotate("A", (x[j - 1], y[j - 1]), textcoords="offset points", xytext=(5, 5))
        ax.annotate("B", (x[j], y[j]), textcoords="offset points", xytext=(5, 5))

    # Footprints at a few instants, evenly in time, start and end included.
    child = rectangle(0.0, 0.0, world["child_length_m"], world["child_width_m"])
    n_shots = 6
    shots = sorted({int(np.searchsorted(t, s)) for s in np.linspace(t[0], t[-1], n_shots)})
    shots = [min(i, len(t) - 1) for i in shots]
    for i in shots:
        p = transform(child, x[i], y[i], yaw[i])
        ax.fill(p[:, 0], p[:, 1], facecolor=(0.78, 0.67, 0.16, 0.35), edgecolor="0.3", lw=0.7)
        nose = transform(np.array([[0.0, 0.0], [world["child_length_m"] * 0.6, 0.0]]),
                         x[i], y[i], yaw[i])
        ax.plot(nose[:, 0], nose[:, 1], color="0.3", lw=0.7)

    ax.plot(x[0], y[0], "o", color="tab:green", ms=7, zorder=5)
    ax.annotate("Sc", (x[0], y[0]), textcoords="offset points", xytext=(6, -12))
    ax.plot(x[-1], y[-1], "s", color="tab:red", ms=6, zorder=5)

    handles = [
        Line2D([], [], color="tab:blue", lw=1.6, label="child path"),
        Line2D([], [], marker="o", color="tab:green", ls="", label="start Sc"),
        Line2D([], [], marker="s", color="tab:red", ls="", label="end"),
        matplotlib.patches.Patch(facecolor=(0.78, 0.67, 0.16, 0.35), edgecolor="0.3",
                                 label="child footprint"),
        Line2D([], [], color="0.55", ls="--", label="mother at start"),
        Line2D([], [], color="k", label="mother at end"),
    ]
    ax.legend(handles=handles, loc="best", fontsize=8, framealpha=0.85)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.grid(True, lw=0.4, alpha=0.5)
    ax.set_title("docking trajectory" + summary_note(summary), fontsize=10)
    fig.tight_layout()
    save(fig, path)


def summary_note(summary):
    parts = []
    if "mode" in summary:
        parts.append(str(summary["mode"]))
    if "success" in summary:
        parts.append("success" if summary["success"] else
                     "failed" + (": %s" % summary["failure"] if summary.get("failure") else ""))
    if isinstance(summary.get("time_s"), (int, float)):
        parts.append("%.1f s" % summary["time_s"])
    return " (" + ", ".join(parts) + ")" if parts else ""


def masked(values, keep):
    """values where keep, NaN elsewhere: matplotlib leaves gaps at NaN."""
    out = np.array(values, dtype=float)
    out[~keep] = np.nan
    return out


def kh_label(summary, path):
    """features.csv's kh as summary.json names it (features_kh)."""
    source = summary.get("features_kh", "raw")
    if source not in KH_LABELS:
        raise InputError("%s: features_kh: '%s' is not one of %s"
                         % (path, source, ", ".join(sorted(KH_LABELS))))
    return KH_LABELS[source]


def plot_features(feat, image_width_px, kh_name, path):
    save(features_figure(feat, image_width_px, kh_name), path)


def features_figure(feat, image_width_px, kh_name):
    """The figure of features.png (kh_name: kh's label, kh_label())."""
    t = feat["t_s"]
    found = feat["found"] > 0.5
    model = feat["model_in_view"] > 0.5
    u_star = masked(feat["uh_px"] / image_width_px, found)
    s_star = masked(feat["su_px"] / image_width_px, found)
    kh = masked(feat["kh"], found)
    model_u = masked(feat["model_uh_px"] / image_width_px, model)
    model_s = masked(feat["model_su_px"] / image_width_px, model)
    model_kh = masked(feat["model_kh"], model)

    fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(6.4, 5.2))
    ax1.plot(t, u_star, color="tab:blue", lw=1.4, label="u* = uh/W")
    ax1.plot(t, s_star, color="tab:orange", lw=1.4, label="s* = su/W")
    ax1.plot(t, model_u, color="tab:blue", lw=0.8, ls="--", label="u* model")
    ax1.plot(t, model_s, color="tab:orange", lw=0.8, ls="--", label="s* model")
    ax1.axhline(0.5, color="0.6", lw=0.6, ls=":")
    ax1.set_ylabel("u*, s*")
    ax1.legend(loc="best", fontsize=8, ncol=2)
    ax1.grid(True, lw=0.4, alpha=0.5)

    ax2.plot(t, kh, color="tab:green", lw=1.4, label=kh_name)
    # Beside the raw slope, the roll-corrected kh the child acted on, when recorded.
    if "kh_corrected" in feat and kh_name == KH_LABELS["raw"]:
        ax2.plot(t, masked(feat["kh_corrected"], found), color="tab:purple", lw=1.0,
                 label=KH_LABELS["roll_corrected"] + ", acted on")
    ax2.plot(t, model_kh, color="tab:green", lw=0.8, ls="--", label="kh model")
    ax2.axhline(0.0, color="0.6", lw=0.6, ls=":")
    ax2.set_ylabel("kh")
    ax2.set_xlabel("t (s)")
    ax2.legend(loc="best", fontsize=8)
    ax2.grid(True, lw=0.4, alpha=0.5)
    # Shade where no features were extracted (the gaps of the measured curves).
    for ax in (ax1, ax2):
        for a, b in runs(~found, t):
            ax.axvspan(a, b, color="0.9", lw=0)
    ax1.set_title("image features (W = %g px; shaded: not found)" % image_width_px, fontsize=10)
    fig.tight_layout()
    return fig


def runs(mask, t):
    """(t_start, t_end) of each run of True in mask; a run ends at the next sample."""
    out = []
    i, n = 0, len(mask)
    while i < n:
        if mask[i]:
            j = i
            while j + 1 < n and mask[j + 1]:
                j += 1
            out.append((t[i], t[min(j + 1, n - 1)]))
            i = j + 1
        else:
            i += 1
    return out


def plot_states(states, path):
    save(states_figure(states), path)


def states_figure(states):
    """The figure of states.png, from load_run()'s states (with c_code and m_code)."""
    t = states["t_s"]
    docked = states["c_code"] == C_DOCKED_CODE
    fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(6.4, 4.6))
    # Both scales reach the docked end of the success path (child docked, mother holding)
    # even when a run never gets there, and the undocking states only when it does.
    for ax, values, names, text, label, top in (
            (ax1, states["c_code"], C_STATE_NAMES, states["child_state"], "(a) c_state", 5),
            (ax2, states["m_code"], M_STATE_NAMES, states["mother_state"], "(b) m_state", 5)):
        n = max(top, int(np.max(values))) + 1
        for a, b in runs(docked, t):
            ax.axvspan(a, b if b > a else a + 1e-3, color="tab:green", alpha=0.15, lw=0)
        ax.step(t, values, where="post", color="tab:blue", lw=1.5)
        ax.set_yticks(range(n))
        ax.set_yticklabels(["%d %s" % (i, nm) if i else nm for i, nm in enumerate(names[:n])])
        ax.set_ylim(-0.4, n - 0.6)
        ax.set_ylabel(label)
        ax.grid(True, axis="y", lw=0.4, alpha=0.5)
        # Name the states the scale lumps into "other" (backing_off, failed, ...).
        value_is_other = values < 0.5
        for a, _ in runs(value_is_other, t):
            i = int(np.searchsorted(t, a))
            ax.annotate(text[i], (a, 0.0), textcoords="offset points", xytext=(2, 4),
                        fontsize=7, color="0.3")
    # The moment docked, marked: a run ends there, where its band has no width yet.
    for a, _ in runs(docked, t)[:1]:
        ax1.plot([a], [C_DOCKED_CODE], "o", color="tab:green", ms=5, zorder=5)
        ax1.annotate("docked at %.1f s" % a, (a, C_DOCKED_CODE), textcoords="offset points",
                     xytext=(-6, -12), ha="right", fontsize=8, color="tab:green")
    ax2.set_xlabel("t (s)")
    ax1.set_title("task states (1-4, 1-3: Fig. 14's; shaded: docked)", fontsize=10)
    fig.tight_layout()
    return fig


def load_run(run_dir):
    """Reads and checks one run directory; raises InputError naming the bad file.

    Returns {"trajectory", "features", "states", "world", "image_width_px", "summary"}.
    """
    traj = read_csv(os.path.join(run_dir, "trajectory.csv"), TRAJECTORY_COLUMNS)
    feat = read_csv(os.path.join(run_dir, "features.csv"), FEATURES_COLUMNS)
    states_path = os.path.join(run_dir, "states.csv")
    states = read_csv(states_path, STATES_COLUMNS, STATES_TEXT_COLUMNS)
    state_codes(states, states_path)
    features_path = os.path.join(run_dir, "features.csv")
    if optional_columns(features_path, ["kh_corrected"]):
        feat["kh_corrected"] = read_csv(features_path, ["t_s", "kh_corrected"])["kh_corrected"]
    world, image_width_px, summary = read_summary(run_dir)
    kh_name = kh_label(summary, os.path.join(run_dir, "summary.json"))
    for name, data in (("trajectory.csv", traj), ("features.csv", feat)):
        for c, v in data.items():
            if c != "t_s" and np.any(np.isinf(v)):
                raise InputError("%s: column %s: infinite value"
                                 % (os.path.join(run_dir, name), c))
    return {"trajectory": traj, "features": feat, "states": states, "world": world,
            "image_width_px": image_width_px, "summary": summary, "kh_name": kh_name}


def write_plots(run, out_dir):
    """Writes trajectory.png, features.png and states.png of a load_run() into out_dir."""
    plot_trajectory(run["trajectory"], run["world"], run["summary"],
                    os.path.join(out_dir, "trajectory.png"))
    plot_features(run["features"], run["image_width_px"], run["kh_name"],
                  os.path.join(out_dir, "features.png"))
    plot_states(run["states"], os.path.join(out_dir, "states.png"))


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        sys.stderr.write("usage: %s RUN_DIR\n" % PROG)
        return 2
    run_dir = argv[1]
    if not os.path.isdir(run_dir):
        sys.stderr.write("%s: %s: not a directory\n" % (PROG, run_dir))
        return 1
    try:
        run = load_run(run_dir)
    except InputError as e:
        sys.stderr.write("%s: %s\n" % (PROG, e))
        return 1

    # Matplotlib's own defaults, whatever a matplotlibrc says, so the output is the same.
    matplotlib.rcdefaults()
    write_plots(run, run_dir)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
