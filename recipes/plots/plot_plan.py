#!/usr/bin/python3
"""Plots of a `sotp plan` output directory (the paper's Figs. 4-7).

Usage: /usr/bin/python3 plot_plan.py OUTDIR [--dest DIR]

Reads from OUTDIR (every file optional; a plot whose data is missing is skipped with a message):
  summary.json               tolerances and limits, if present (pp.tol_joint_rad, pp.tol_cartesian_mm,
                             tp.limits.velocity / tp.limits.torque as lists, execution.accuracy_mm)
  key_nodes.csv              s, q1..qn                    -> pp_joints.png      (Fig. 4)
  trajectory.csv             t, s, q1..qn, qd1..qdn, tau1..taun
                                                          -> tp_trajectory.png  (Fig. 6)
  pp_error_per_interval.csv  iteration, s_start, s_end, joint_error
  pp_iterations.csv          iteration, nodes, max_joint_error_rad, max_cartesian_error_mm
                                                          -> pp_errors.png      (Fig. 5)
  servo.csv                  t, q1..qn, qd1..qdn, deviation_mm [, s_mm, x_mm, y_mm, z_mm,
                             tool_speed_mm_s] (tool speed along s; with tp.limits.jerk set, the
                             servo-period jerk becomes a fourth panel of tp_trajectory.png)
  path.csv                   s, x, y, z (the ideal path, mm)
                                                          -> cartesian_path.png (Fig. 7)
Columns are found by name, so extra columns are fine. PNGs are written to a temporary file and
renamed, so a reader never sees a half-written plot. Exit status: 0 when every plot with data was
written, 1 if a plot failed, 2 for a bad command line.
"""

import csv
import json
import os
import re
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_csv(path):
    """Returns {column: np.array} or None when the file is missing or has no data rows."""
    if not os.path.exists(path):
        return None
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    if len(rows) < 2:
        return None
    header = [h.strip() for h in rows[0]]
    data = np.array([[float(x) for x in r] for r in rows[1:]], dtype=float)
    if data.ndim != 2 or data.shape[1] != len(header):
        raise ValueError(f"{path}: rows do not match the header's {len(header)} columns")
    return {name: data[:, i] for i, name in enumerate(header)}


def columns(table, prefix):
    """The columns named prefix1, prefix2, ... in joint order, as a K x n array (or None)."""
    pat = re.compile(r"^" + re.escape(prefix) + r"(\d+)$")
    found = sorted((int(m.group(1)), k) for k in table for m in [pat.match(k)] if m)
    if not found:
        return None
    return np.column_stack([table[k] for _, k in found])


def first_column(table, *names):
    for n in names:
        if n in table:
            return table[n]
    return None


def nested(d, *keys):
    for k in keys:
        if not isinstance(d, dict) or k not in d:
            return None
        d = d[k]
    return d


def save(fig, dest):
    """Writes fig to dest atomically (temporary file in the same directory, then rename)."""
    directory = os.path.dirname(os.path.abspath(dest))
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(dest) + ".", suffix=".tmp",
                               dir=directory)
    try:
        with os.fdopen(fd, "wb") as f:
            fig.savefig(f, format="png", dpi=120)
        os.replace(tmp, dest)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    finally:
        plt.close(fig)
    print(f"wrote {dest}")


def plot_joints(src, summary, dest):
    key = read_csv(os.path.join(src, "key_nodes.csv"))
    if key is None:
        return "key_nodes.csv missing"
    q_key = columns(key, "q")
    fig, ax = plt.subplots(figsize=(8, 4.5))
    traj = read_csv(os.path.join(src, "trajectory.csv"))
    q_traj = columns(traj, "q") if traj is not None and "s" in traj else None
    for j in range(q_key.shape[1]):
        color = f"C{j}"
        if q_traj is not None:
            ax.plot(traj["s"], q_traj[:, j], color=color, lw=1.2)
        ax.plot(key["s"], q_key[:, j], "o" if q_traj is not None else "o-", color=color, ms=3,
                lw=1.0, label=f"q{j + 1}")
    ax.set_xlabel("path parameter s [mm]")
    ax.set_ylabel("joint position [rad]")
    ax.set_title(f"Path planning: joint path and {len(key['s'])} key nodes")
    ax.grid(alpha=0.3)
    ax.legend(ncol=min(6, q_key.shape[1]), fontsize=8)
    save(fig, dest)
    return None


def plot_errors(src, summary, dest):
    per = read_csv(os.path.join(src, "pp_error_per_interval.csv"))
    its = read_csv(os.path.join(src, "pp_iterations.csv"))
    if per is None and its is None:
        return "pp_error_per_interval.csv and pp_iterations.csv missing"
    panels = (per is not None) + (its is not None)
    fig, axes = plt.subplots(panels, 1, figsize=(8, 3.6 * panels), squeeze=False)
    axes = axes[:, 0]
    tol = nested(summary, "pp", "tol_joint_rad")
    if per is not None:
        ax = axes[0]
        for i, it in enumerate(np.unique(per["iteration"])):
            sel = per["iteration"] == it
            s0, s1, e = per["s_start"][sel], per["s_end"][sel], per["joint_error"][sel]
            order = np.argsort(s0)
            s0, s1, e = s0[order], s1[order], np.maximum(e[order], 1e-300)
            ax.step(np.append(s0, s1[-1]), np.append(e, e[-1]), where="post", color=f"C{i}",
                    label=f"iteration {int(it)} ({len(e) + 1} nodes)")
        if tol is not None:
            ax.axhline(tol, color="k", ls="--", lw=1, label=f"tolerance {tol:g} rad")
        ax.set_yscale("log")
        ax.set_xlabel("path parameter s [mm]")
        ax.set_ylabel("joint-space error per interval [rad]")
        ax.set_title("Mesh refinement: error per interval")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    if its is not None:
        ax = axes[-1]
        it = its["iteration"]
        ax.semilogy(it, its["max_joint_error_rad"], "o-", label="max joint error [rad]")
        if "max_cartesian_error_mm" in its:
            ax.semilogy(it, its["max_cartesian_error_mm"], "s-", label="max Cartesian error [mm]")
        if "nodes" in its:
            for x, y, n in zip(it, its["max_joint_error_rad"], its["nodes"]):
                ax.annotate(f"{int(n)}", (x, y), textcoords="offset points", xytext=(4, 4),
                            fontsize=8)
        ax.set_xlabel("refinement iteration (labels: nodes)")
        ax.set_ylabel("max error")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    fig.tight_layout()
    save(fig, dest)
    return None


def plot_trajectory(src, summary, dest):
    traj = read_csv(os.path.join(src, "trajectory.csv"))
    if traj is None or "t" not in traj:
        return "trajectory.csv missing"
    t = traj["t"]
    blocks = [("q", "position [rad]", None), ("qd", "velocity [rad/s]", "velocity"),
              ("tau", "torque [N m]", "torque")]
    # With a jerk limit: a fourth panel, the jerk between the mean accelerations of consecutive
    # servo periods (servo.csv), the measure of the execution check.
    jerk_limits = nested(summary, "tp", "limits", "jerk")
    servo = read_csv(os.path.join(src, "servo.csv"))
    jerk = None
    if (isinstance(jerk_limits, list) and any(isinstance(v, (int, float)) for v in jerk_limits)
            and servo is not None and columns(servo, "qd") is not None):
        ts, qd = servo["t"], columns(servo, "qd")
        dt = np.diff(ts)
        keep = dt > 0
        mean_acc = np.diff(qd, axis=0)[keep] / dt[keep, None]
        mid = 0.5 * (ts[:-1] + ts[1:])[keep]
        if len(mid) > 1:
            jerk = (mid[1:], np.diff(mean_acc, axis=0) / np.diff(mid)[:, None])
    panels = 4 if jerk is not None else 3
    fig, axes = plt.subplots(panels, 1, figsize=(8, 3 * panels), sharex=True)
    if jerk is not None:
        ax = axes[3]
        for j in range(jerk[1].shape[1]):
            ax.plot(jerk[0], jerk[1][:, j], color=f"C{j}", lw=1.0, label=f"jerk{j + 1}")
            lim = jerk_limits[j] if j < len(jerk_limits) else None
            if isinstance(lim, (int, float)):
                ax.axhline(lim, color=f"C{j}", ls=":", lw=0.8)
                ax.axhline(-lim, color=f"C{j}", ls=":", lw=0.8)
        ax.set_ylabel("jerk per servo period [rad/s³]")
        ax.grid(alpha=0.3)
        ax.legend(ncol=min(6, jerk[1].shape[1]), fontsize=7, loc="upper right")
    for ax, (prefix, label, limit_key) in zip(axes, blocks):
        data = columns(traj, prefix)
        if data is None:
            ax.text(0.5, 0.5, f"no {prefix} columns", ha="center", transform=ax.transAxes)
            continue
        for j in range(data.shape[1]):
            ax.plot(t, data[:, j], color=f"C{j}", lw=1.2, label=f"{prefix}{j + 1}")
        limits = nested(summary, "tp", "limits", limit_key) if limit_key else None
        if isinstance(limits, list) and len(limits) == data.shape[1]:
            for j, lim in enumerate(limits):
                if isinstance(lim, (int, float)):
                    ax.axhline(lim, color=f"C{j}", ls=":", lw=0.8)
                    ax.axhline(-lim, color=f"C{j}", ls=":", lw=0.8)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        ax.legend(ncol=min(6, data.shape[1]), fontsize=7, loc="upper right")
    duration = nested(summary, "tp", "duration_s")
    title = "Trajectory planning" + (f": T = {duration:.4g} s" if duration else "")
    axes[0].set_title(title)
    axes[-1].set_xlabel("time t [s]")
    fig.tight_layout()
    save(fig, dest)
    return None


def plot_cartesian(src, summary, dest):
    servo = read_csv(os.path.join(src, "servo.csv"))
    if servo is None or "deviation_mm" not in servo:
        return "servo.csv (with deviation_mm) missing"
    ideal = read_csv(os.path.join(src, "path.csv"))
    xy_exec = all(k in servo for k in ("x_mm", "y_mm"))
    have_xy = xy_exec or (ideal is not None and "x" in ideal and "y" in ideal)
    fig, axes = plt.subplots(1, 2 if have_xy else 1, figsize=(12 if have_xy else 7, 5),
                             squeeze=False)
    axes = axes[0]
    if have_xy:
        ax = axes[0]
        if ideal is not None and "x" in ideal:
            ax.plot(ideal["x"], ideal["y"], "k--", lw=1.0, label="ideal path", zorder=3)
        if xy_exec:
            ax.plot(servo["x_mm"], servo["y_mm"], "C0", lw=1.2, label="executed (servo rate)")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("y [mm]")
        ax.set_title("Cartesian path")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    ax = axes[-1]
    along = first_column(servo, "s_mm", "s")
    x, xlabel = (along, "path parameter s [mm]") if along is not None else (servo["t"], "time t [s]")
    dev = servo["deviation_mm"]
    ax.plot(x, dev * 1000.0, "C3", lw=1.0)
    accuracy = nested(summary, "execution", "accuracy_mm")
    if accuracy is None:
        accuracy = 0.02
    ax.axhline(accuracy * 1000.0, color="k", ls="--", lw=1, label=f"accuracy {accuracy:g} mm")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("deviation from the ideal path [µm]")
    ax.set_title(f"Deviation at servo rate: max {dev.max() * 1000:.3g} µm, "
                 f"RMS {np.sqrt(np.mean(dev ** 2)) * 1000:.3g} µm")
    ax.set_ylim(bottom=0.0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower right")
    if "tool_speed_mm_s" in servo:  # tool speed along s on a second axis
        ax2 = ax.twinx()
        ax2.plot(x, servo["tool_speed_mm_s"], "C2", lw=1.0, label="tool speed")
        lim = nested(summary, "tp", "limits", "tool_speed_mm_s")
        if isinstance(lim, (int, float)):
            ax2.axhline(lim, color="C2", ls=":", lw=1, label=f"tool speed limit {lim:g} mm/s")
        ax2.set_ylabel("tool speed [mm/s]", color="C2")
        ax2.set_ylim(bottom=0.0)
        ax2.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    save(fig, dest)
    return None


PLOTS = [("pp_joints.png", plot_joints), ("pp_errors.png", plot_errors),
         ("tp_trajectory.png", plot_trajectory), ("cartesian_path.png", plot_cartesian)]


def main(argv):
    args = argv[1:]
    dest_dir = None
    if "--dest" in args:
        i = args.index("--dest")
        if i + 1 >= len(args):
            print("plot_plan.py: --dest needs a directory", file=sys.stderr)
            return 2
        dest_dir = args[i + 1]
        del args[i:i + 2]
    if len(args) != 1 or not os.path.isdir(args[0]):
        print("usage: plot_plan.py OUTDIR [--dest DIR]  (OUTDIR must be a directory)",
              file=sys.stderr)
        return 2
    src = args[0]
    dest_dir = dest_dir or src
    os.makedirs(dest_dir, exist_ok=True)
    summary = {}
    summary_path = os.path.join(src, "summary.json")
    if os.path.exists(summary_path):
        try:
            with open(summary_path) as f:
                summary = json.load(f)
        except (OSError, ValueError) as e:
            print(f"plot_plan.py: ignoring unreadable summary.json: {e}", file=sys.stderr)
    status = 0
    for name, fn in PLOTS:
        try:
            skipped = fn(src, summary, os.path.join(dest_dir, name))
            if skipped:
                print(f"skipped {name}: {skipped}")
        except Exception as e:  # one bad file must not cost the other plots
            print(f"plot_plan.py: {name} failed: {e}", file=sys.stderr)
            status = 1
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv))
