# Paper Fig. 1 under both fidelities (issue 9): the Well-, Ill- and Null-informed methods and the
# baseline, 2 to 256 robots, 10 runs per point, each on the planar disc and the full 3D s-bot.
# 4 x 8 x 2 x 10 = 640 runs.
#   battswarm batch configs/fidelity_fig1.yaml -o out/fidelity_fig1
#   battswarm plot out/fidelity_fig1 --figure fig1_fidelity   # Fig. 1, the fidelities overlaid
#   battswarm report out/fidelity_fig1                         # report.md: "Fidelities compared"
name: fidelity_fig1
base: paper.yaml
sweep:
  method: [well, ill, null, baseline]
  swarm.size: [2, 4, 8, 16, 32, 64, 128, 256]
  swarm.fidelity: [planar, full]
seeds: 10
# the paper's four claims, judged in the report (configs/analyses/paper_claims.yaml), and
# whether the two fidelities agree within 5 % on eta' at each method and size (TOST)
analysis:
  include: [paper_claims]
  equivalence:
    - name: fidelities_agree
      statement: the full 3D s-bot and the planar model agree within 5 % on η′
      treatment: {swarm.fidelity: full}
      reference: {swarm.fidelity: planar}
      margin: 0.05
      relative: true
