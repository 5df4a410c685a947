# Paper Fig. 1 on the full 3D s-bot fidelity (docs/method.md: one ODE rigid body per s-bot under
# gravity, driven by friction between its treels and the floor): the Well-, Ill- and Null-informed methods and the
# baseline; 20 runs per point. 4 x 8 x 20 = 640 runs.
#   battswarm batch configs/paper_fig1_full.yaml -o out/paper_fig1_full    (README "Results")
name: paper_fig1_full
base: paper.yaml
run:
  swarm: {fidelity: full}
sweep:
  method: [well, ill, null, baseline]
  swarm.size: [2, 4, 8, 16, 32, 64, 128, 256]
seeds: 20
# the paper's four claims, judged in the report (configs/analyses/paper_claims.yaml)
analysis:
  include: [paper_claims]
