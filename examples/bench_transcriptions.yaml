# `sotp bench examples/bench_transcriptions.yaml --out out/bench` (also `make bench`): every
# transcription on every built-in problem with Ipopt (exact Hessian and the L-BFGS preset), on
# uniform meshes of 10 to 320 intervals. The error is against each problem's known optimum, or
# (cart-pole, which has none) against a Hermite-Simpson solve on 8 x 320 = 2560 intervals.
# A transcription added to sotp is benchmarked by adding its name below (or `transcriptions: all`);
# radau runs with its default degree K = 3 (`{name: radau, degree: 5}` for another).
problems: all
transcriptions: [trapezoidal, hermite-simpson, hermite-simpson-compressed, radau]
solvers: [ipopt, ipopt-lbfgs]
solver_options: {tolerance: 1e-10}
intervals: [10, 20, 40, 80, 160, 320]
reference: {source: auto, transcription: hermite-simpson, solver: ipopt}
cell_time_limit_s: 30
