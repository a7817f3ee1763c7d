#!/usr/bin/env python3
"""Plans the paper's ROCR6 circle (examples/rocr6_circle.yaml) from Python and plots the joint
paths of path planning, the joint trajectories and the planned torques of trajectory planning.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plan_circle.py [OUT_DIR]

Writes OUT_DIR (default out/plan_circle_py) with the files of `sotp plan --out` and
plan_circle.png.
"""

import logging
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import sotp  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
config = os.path.join(here, "..", "rocr6_circle.yaml")
out = sys.argv[1] if len(sys.argv) > 1 else os.path.join("out", "plan_circle_py")

logging.basicConfig(level=logging.INFO, format="%(message)s")  # the plan's progress lines
result = sotp.plan(config)
print(f"status {result.status}: {result.message}")
tp = result.summary["tp"]
print(f"duration {tp['duration_s']:.6f} s, {len(result.key_s)} key nodes, "
      f"energy {tp['energy']:.4g} (N m)^2 s")
result.save(out)

names = result.model.joint_names
traj = result.trajectory
fig, ax = plt.subplots(3, 1, figsize=(8, 10))
for j, name in enumerate(names):
    ax[0].plot(result.key_s, result.key_q[:, j], ".-", label=name)
    ax[1].plot(traj["t"], traj["q"][:, j], label=name)
    ax[2].plot(traj["t"], traj["tau"][:, j], label=name)
ax[0].set(xlabel="s [mm]", ylabel="q [rad]", title="PP: joint path at the key nodes")
ax[1].set(xlabel="t [s]", ylabel="q [rad]", title="TP: joint trajectories")
ax[2].set(xlabel="t [s]", ylabel="tau [N m]", title="TP: planned joint torques")
for a in ax:
    a.grid(True)
    a.legend(fontsize=7, ncol=3)
fig.tight_layout()
png = os.path.join(out, "plan_circle.png")
fig.savefig(png, dpi=110)
print(f"wrote {out}/ and {png}")
