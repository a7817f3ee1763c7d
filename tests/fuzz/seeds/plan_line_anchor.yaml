model: rocr6
path: {type: line, start: [350, 350, 300], end: [350, 450, 300]}
orientation: none
pp: &p {intervals: 9}
tp: {formulation: full, limits: {torque: 100, velocity: [1,1,1,1,1,1]}}
execution: {servo_period_s: 0.004, simulate: off}
time_budget_s: 60
