# Do the two fidelities agree? Fig. 1 under both, on fresh seeds (issue 19): configs/fidelity_fig1.yaml's
# runs are byte-identical copies of seeds 0-9 of the Fig. 1 batches, so they are no new evidence. Seeds
# 20-39 are used by no committed batch; 20-29 fitted the time this study had (about 6.5 minutes per seed
# under both fidelities on the shared 2-core machine; docs/results/fidelity_fresh.md), 30-39 extend it.
# 4 methods x 8 sizes x 2 fidelities x 10 seeds = 640 runs.
#   battswarm batch configs/fidelity_fresh.yaml -o out/fidelity_fresh
#   battswarm report out/fidelity_fresh    # report.md: "Fidelities compared", TOST per point
# Seeds are innermost, so with N seeds `--shard K/(2N)` runs one seed under one fidelity (K < N: planar,
# else full), and shards run one after another into the same -o folder add up to the batch.
name: fidelity_fresh
base: paper.yaml
run:                   # the analysis reads summaries only
  output: {timeseries: false, rounds: false}
sweep:
  method: [well, ill, null, baseline]
  swarm.size: [2, 4, 8, 16, 32, 64, 128, 256]
  swarm.fidelity: [planar, full]
seeds: [20, 21, 22, 23, 24, 25, 26, 27, 28, 29]
# equivalence (TOST, Holm over the 32 points) of full against planar, at +-5 % and +-10 %, on eta'
# and on r; each entry's evidence gives every point's verdict: equivalent, different, not determined
analysis:
  include: [paper_claims]
  also_measures: [eta_prime_equal_work]
  equivalence:
    - name: fidelities_agree_eta_5
      statement: the full 3D s-bot and the planar model agree within 5 % on η′
      treatment: {swarm.fidelity: full}
      reference: {swarm.fidelity: planar}
      measure: eta_prime
      margin: 0.05
      relative: true
    - name: fidelities_agree_eta_10
      statement: the full 3D s-bot and the planar model agree within 10 % on η′
      treatment: {swarm.fidelity: full}
      reference: {swarm.fidelity: planar}
      measure: eta_prime
      margin: 0.10
      relative: true
    - name: fidelities_agree_r_5
      statement: the full 3D s-bot and the planar model agree within 5 % on r
      treatment: {swarm.fidelity: full}
      reference: {swarm.fidelity: planar}
      measure: resources_collected
      margin: 0.05
      relative: true
    - name: fidelities_agree_r_10
      statement: the full 3D s-bot and the planar model agree within 10 % on r
      treatment: {swarm.fidelity: full}
      reference: {swarm.fidelity: planar}
      measure: resources_collected
      margin: 0.10
      relative: true
