#!/usr/bin/python3
"""Plots of a `sotp bench` table.

Usage: /usr/bin/python3 plot_bench.py BENCH.csv [--dest DIR]

Reads the columns problem, transcription, solver, intervals, relative_error, solve_s and status
of bench.csv and writes to DIR (default: the CSV's folder)
  bench_error_vs_time.png       relative error of the objective against solve time, log-log,
                                one panel per problem, one line per method (transcription, solver)
                                through its meshes in order of intervals
  bench_error_vs_intervals.png  the same errors against the number of mesh intervals
Only solved cells (status solved or acceptable) with a positive error are drawn; an error of
exactly 0 is drawn at 1e-16. PNGs are written to a temporary file and renamed. Exit status: 0
done, 1 a plot failed, 2 a bad command line or an unreadable CSV.
"""

import csv
import math
import os
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FLOOR = 1e-16


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    try:
        v = float(text)
    except (TypeError, ValueError):
        return math.nan
    return v


def series(rows):
    """{problem: {method: [(intervals, solve_s, error)]}} of the solved cells, in file order."""
    out = {}
    for r in rows:
        problem = r["problem"]
        method = r["transcription"] + " / " + r["solver"]
        out.setdefault(problem, {}).setdefault(method, [])
        if r["status"] not in ("solved", "acceptable"):
            continue
        err = number(r["relative_error"])
        t = number(r["solve_s"])
        n = number(r["intervals"])
        if not (math.isfinite(err) and math.isfinite(t) and t > 0 and n > 0):
            continue
        out[problem][method].append((n, t, max(err, FLOOR)))
    return out


def save(fig, path):
    directory = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(suffix=".png", dir=directory)
    os.close(fd)
    try:
        fig.savefig(tmp, format="png", dpi=110)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    plt.close(fig)


def plot(data, x_index, x_label, title, path):
    problems = list(data)
    cols = min(4, max(1, len(problems)))
    rows = int(math.ceil(len(problems) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.4 * rows), squeeze=False)
    methods = sorted({m for p in problems for m in data[p]})
    # Colour by transcription, line style by solver, so that methods whose errors coincide (the
    # same NLP solved by two solvers) stay visible.
    transcriptions = sorted({m.split(" / ")[0] for m in methods})
    solvers = sorted({m.split(" / ")[1] for m in methods})
    styles = ["-", "--", ":", "-."]
    colors = {m: plt.cm.tab10(transcriptions.index(m.split(" / ")[0]) % 10) for m in methods}
    lines = {m: styles[solvers.index(m.split(" / ")[1]) % len(styles)] for m in methods}
    for k, problem in enumerate(problems):
        ax = axes[k // cols][k % cols]
        for method, points in data[problem].items():
            if not points:
                continue
            pts = sorted(points, key=lambda p: p[0])  # in mesh order, whatever the x axis
            ax.loglog([p[x_index] for p in pts], [p[2] for p in pts], marker="o", ms=3,
                      linestyle=lines[method], color=colors[method], label=method)
        ax.set_title(problem, fontsize=9)
        ax.set_xlabel(x_label, fontsize=8)
        ax.set_ylabel("relative error of J", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(True, which="both", alpha=0.3)
    for k in range(len(problems), rows * cols):
        axes[k // cols][k % cols].axis("off")
    handles = [plt.Line2D([], [], color=colors[m], linestyle=lines[m], marker="o", ms=3)
               for m in methods]
    fig.legend(handles, methods, loc="lower center", ncol=min(4, len(methods)), fontsize=8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout(rect=(0, 0.04 + 0.03 * math.ceil(len(methods) / 4), 1, 0.96))
    save(fig, path)


def main(argv):
    args = argv[1:]
    dest = None
    if "--dest" in args:
        i = args.index("--dest")
        if i + 1 >= len(args):
            print("plot_bench.py: --dest needs a directory", file=sys.stderr)
            return 2
        dest = args[i + 1]
        del args[i:i + 2]
    if len(args) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        rows = read_rows(args[0])
    except OSError as e:
        print(f"plot_bench.py: cannot read {args[0]}: {e}", file=sys.stderr)
        return 2
    dest = dest or os.path.dirname(os.path.abspath(args[0]))
    data = series(rows)
    if not data:
        print("plot_bench.py: no rows; no plots", file=sys.stderr)
        return 0
    status = 0
    for x_index, x_label, name in ((1, "solve time (s)", "bench_error_vs_time.png"),
                                   (0, "mesh intervals", "bench_error_vs_intervals.png")):
        path = os.path.join(dest, name)
        try:
            plot(data, x_index, x_label, "sotp bench: error of the objective vs " + x_label, path)
            print(f"wrote {path}")
        except Exception as e:  # noqa: BLE001 - one failed plot must not stop the other
            print(f"plot_bench.py: {name} failed: {e}", file=sys.stderr)
            status = 1
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv))
