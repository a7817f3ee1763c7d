#!/bin/bash
# Runs recipes/plots/plot_plan.py on a tiny synthetic `sotp plan` output directory and checks that
# every PNG is written (and no temporary file left), then that missing optional files are skipped.
# Usage: plot_test.sh PYTHON PLOT_SCRIPT WORKDIR
set -euo pipefail
PY=$1 SCRIPT=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK/full"

"$PY" - "$WORK/full" <<'PYEOF'
import json, math, sys
d = sys.argv[1]
n, L, T = 3, 200 * math.pi, 5.0
def w(name, header, rows):
    with open(f"{d}/{name}", "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join(f"{x:.9g}" for x in r) + "\n")
q = lambda s, j: 0.5 * math.sin(s / 100 + j)
w("key_nodes.csv", ["s"] + [f"q{j+1}" for j in range(n)],
  [[s] + [q(s, j) for j in range(n)] for s in (L * i / 8 for i in range(9))])
traj = []
for k in range(41):
    t = T * k / 40; s = L * (1 - math.cos(math.pi * t / T)) / 2
    traj.append([t, s] + [q(s, j) for j in range(n)] + [0.1 * math.cos(s / 100 + j) for j in range(n)]
                + [2 * math.sin(t + j) for j in range(n)])
w("trajectory.csv", ["t", "s"] + [f"q{j+1}" for j in range(n)] + [f"qd{j+1}" for j in range(n)]
  + [f"tau{j+1}" for j in range(n)], traj)
servo = []
for k in range(251):
    t = T * k / 250; s = L * (1 - math.cos(math.pi * t / T)) / 2; dev = 0.005 * (1 + math.sin(s / 30))
    sd = L * math.pi / (2 * T) * math.sin(math.pi * t / T)
    servo.append([t] + [q(s, j) for j in range(n)] + [0.001 * sd * math.cos(s / 100 + j) for j in range(n)]
                 + [dev, s, 250 + 100 * math.cos(s / 100), 350 + 100 * math.sin(s / 100), 300, sd])
w("servo.csv", ["t"] + [f"q{j+1}" for j in range(n)] + [f"qd{j+1}" for j in range(n)]
  + ["deviation_mm", "s_mm", "x_mm", "y_mm", "z_mm", "tool_speed_mm_s"], servo)
w("path.csv", ["s", "x", "y", "z"],
  [[s, 250 + 100 * math.cos(s / 100), 350 + 100 * math.sin(s / 100), 300]
   for s in (L * i / 100 for i in range(101))])
w("pp_iterations.csv", ["iteration", "nodes", "max_joint_error_rad", "max_cartesian_error_mm"],
  [[0, 20, 6e-2, 1.0], [1, 28, 1.4e-2, 0.1], [2, 39, 9e-4, 1e-3]])
rows = []
for it, nodes in ((0, 20), (1, 28), (2, 39)):
    for i in range(nodes - 1):
        rows.append([it, L * i / (nodes - 1), L * (i + 1) / (nodes - 1),
                     10.0 ** (-1 - it) * (1.5 + math.sin(i))])
w("pp_error_per_interval.csv", ["iteration", "s_start", "s_end", "joint_error"], rows)
json.dump({"status": "ok", "pp": {"tol_joint_rad": 1e-3}, "tp": {"duration_s": T,
           "limits": {"velocity": [0.2] * n, "torque": [3.0] * n, "jerk": [500.0] * n,
                                     "tool_speed_mm_s": 200.0}}}, open(f"{d}/summary.json", "w"))
PYEOF

"$PY" "$SCRIPT" "$WORK/full"
for f in pp_joints pp_errors tp_trajectory cartesian_path; do
  png="$WORK/full/$f.png"
  [[ -s "$png" ]] || { echo "FAIL: $png not written"; exit 1; }
  [[ "$(head -c 4 "$png" | tail -c 3)" == "PNG" ]] || { echo "FAIL: $png is not a PNG"; exit 1; }
done
if ls -A "$WORK/full" | grep -q '\.tmp$'; then echo "FAIL: temporary files left"; exit 1; fi

# Optional files missing: the affected plots are skipped, the others still written, exit 0.
mkdir -p "$WORK/partial"
cp "$WORK/full/key_nodes.csv" "$WORK/full/trajectory.csv" "$WORK/partial/"
out=$("$PY" "$SCRIPT" "$WORK/partial")
echo "$out"
grep -q "skipped cartesian_path.png" <<<"$out" || { echo "FAIL: no skip message"; exit 1; }
grep -q "skipped pp_errors.png" <<<"$out" || { echo "FAIL: no skip message"; exit 1; }
[[ -s "$WORK/partial/pp_joints.png" && -s "$WORK/partial/tp_trajectory.png" ]] || {
  echo "FAIL: available plots not written"; exit 1; }
[[ ! -e "$WORK/partial/cartesian_path.png" ]] || { echo "FAIL: plot without data"; exit 1; }

# A malformed file fails that plot (exit 1) without a partial PNG.
mkdir -p "$WORK/bad"
printf 's,q1\n0,0\n1\n' > "$WORK/bad/key_nodes.csv"
if "$PY" "$SCRIPT" "$WORK/bad"; then echo "FAIL: malformed file accepted"; exit 1; fi
[[ -z "$(ls -A "$WORK/bad" | grep -v key_nodes.csv || true)" ]] || { echo "FAIL: debris left"; exit 1; }
# A missing directory is a usage error.
set +e; "$PY" "$SCRIPT" "$WORK/does-not-exist" 2>/dev/null; rc=$?; set -e
[[ $rc -eq 2 ]] || { echo "FAIL: expected exit 2, got $rc"; exit 1; }
echo "plot_test: OK"
