# The paper's circle as a process would run it (issue 13): a fixed process speed on the
# constant-speed phases, reached from rest and returned to rest along the path, a jerk limit
# (the joint accelerations are continuous, 0 at rest), and Cartesian limits at the tool point.
# The other joint limits are the ROCR6 defaults.
# Run: build/bin/sotp plan examples/rocr6_circle_smooth.yaml --out out/rocr6_circle_smooth
# Keys and defaults: docs/plan.md; the construction: docs/sotp.md, "Process limits".
model: rocr6
path:
  type: circle
  center: [250, 350, 300]    # mm
  radius: 100                # mm
  start: [350, 350, 300]     # mm
q0: [-2.61, 0.47, 0.96, 0.14, -1.57, -2.61]    # rad
qf: [-2.61, 0.47, 0.96, 0.14, -1.57, -2.61]    # rad
qmax: [3.12, 2.55, 2.55, 3.12, 3.12, 3.12]     # rad
pp:
  intervals: 19
  tol_joint_rad: 1.0e-3
  tol_cartesian_mm: 2.0e-3
tp:
  formulation: convex        # the jerk and tool limits and the fixed speed need the convex form
  speed_profile: constant
  cruise_speed_mm_s: 200     # the process speed, exactly, on the constant-speed phases
  ramp_length_mm: 40         # per end, rounded out to whole key-node intervals
  limits:
    jerk: 500                        # rad/s^3, every joint
    tool_speed_mm_s: 210             # |v| at the tool point, mm/s
    tool_acceleration_mm_s2: 2000    # |dv/dt| at the tool point, mm/s^2
execution:
  servo_period_s: 0.004
  simulate: true
