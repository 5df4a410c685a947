# Paper Fig. 2 on the full 3D s-bot fidelity (docs/method.md: one ODE rigid body per s-bot under
# gravity, driven by friction between its treels and the floor): Labella and Liu, each without and with the
# Null-informed method; 20 runs per point. 4 x 8 x 20 = 640 runs.
#   battswarm batch configs/paper_fig2_full.yaml -o out/paper_fig2_full    (README "Results")
name: paper_fig2_full
base: paper.yaml
run:
  swarm: {fidelity: full}
sweep:
  method: [labella, liu, labella+null, liu+null]
  swarm.size: [2, 4, 8, 16, 32, 64, 128, 256]
seeds: 20
# the paper's four claims, judged in the report (configs/analyses/paper_claims.yaml)
analysis:
  include: [paper_claims]
