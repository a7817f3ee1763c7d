problem: brachistochrone
transcription: {name: radau, degree: 4}
intervals: 10
mesh_refinement: {tolerance: 1e-6, max_iterations: 5, max_intervals: 200}
warm_start: project
derivatives: fd-colored
