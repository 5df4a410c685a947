# Paper Fig. 2: eta' against swarm size for Labella and Liu, each without and with the
# Null-informed method; 20 runs per point. 4 x 8 x 20 = 640 runs.
name: paper_fig2
base: paper.yaml
sweep:
  method: [labella, liu, labella+null, liu+null]
  swarm.size: [2, 4, 8, 16, 32, 64, 128, 256]
seeds: 20
# the paper's four claims, judged in the report (configs/analyses/paper_claims.yaml)
analysis:
  include: [paper_claims]
