# Paper Fig. 1: eta' against swarm size for the Well-, Ill- and Null-informed methods and the
# baseline (no energy strategy); 20 runs per point. 4 x 8 x 20 = 640 runs.
#   battswarm batch configs/paper_fig1.yaml            # -> out/paper_fig1/runs.csv
#   battswarm slurm configs/paper_fig1.yaml --array 32 # on a cluster
name: paper_fig1
base: paper.yaml
sweep:
  method: [well, ill, null, baseline]
  swarm.size: [2, 4, 8, 16, 32, 64, 128, 256]
seeds: 20
# the paper's four claims, judged in the report (configs/analyses/paper_claims.yaml)
analysis:
  include: [paper_claims]
