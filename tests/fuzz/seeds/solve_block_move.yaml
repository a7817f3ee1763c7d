problem: block-move
intervals: 20
solver: {name: ipopt, options: {tolerance: 1e-8, mu_strategy: adaptive}}
