# The paper's case (sotp-paper.md §4, ../shared/REFERENCES.md): the ROCR6 on the circle of eq. 65,
# R(s) = (250 + 100 cos(s/100), 350 + 100 sin(s/100), 300) mm, s in [0, 200 pi], tool orientation
# held at that of q0. Run: build/bin/sotp plan examples/rocr6_circle.yaml --out out/rocr6_circle
# Reference: Table 1 ends at 82 key nodes; t_opt = 5.494 s. Keys and defaults: docs/plan.md.
model: rocr6
path:
  type: circle
  center: [250, 350, 300]    # mm
  radius: 100                # mm
  start: [350, 350, 300]     # mm, counter-clockwise about +z from here
orientation:
  type: constant             # the tool orientation at q0
q0: [-2.61, 0.47, 0.96, 0.14, -1.57, -2.61]    # rad
qf: [-2.61, 0.47, 0.96, 0.14, -1.57, -2.61]    # rad (closed path: back to q0)
qmax: [3.12, 2.55, 2.55, 3.12, 3.12, 3.12]     # rad, |q| <= qmax
pp:
  intervals: 19              # 20 nodes, uniform in s
  tol_joint_rad: 1.0e-3      # delta_1
  tol_cartesian_mm: 2.0e-3   # delta_2
  guess: ik                  # the paper used zero (q = 0, u = 0); ik is the better start
tp:
  objective: time-energy     # T + w * integral |tau|^2 dt (eq. 42)
  energy_weight: 1.0
  speed_profile: constant    # ramps at both ends, constant arc speed between (eq. 53)
  intervals_per_phase: 3
execution:
  servo_period_s: 0.004      # the ROCR6 controller's 4 ms
  simulate: true
