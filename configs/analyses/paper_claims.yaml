# The paper's four claims as a declared analysis (docs/analysis.md, "The paper's claims").
# Compiled into battswarm: a batch declares it with `analysis: {include: [paper_claims]}`, and
# `battswarm report DIR --analysis configs/analyses/paper_claims.yaml` applies it to any batch.
# Each claim is judged separately for every combination of the swept keys besides method and
# swarm size (over: [swarm.size]), and again on eta' at equal work (verdicts only).
also_measures: [eta_prime_equal_work]
comparisons:
  - name: claim1
    claim: 1
    statement: every adaptive variant (Well, Ill, Null) beats the baseline on η′ at each swarm size
    treatment: {method: [well, ill, null]}
    reference: {method: baseline}
    over: [swarm.size]
    expect: greater
    holds: all
    label: "{treatment.method} at {swarm.size}"
  - name: claim2
    claim: 2
    statement: Null-informed is the best adaptive variant on η′ at most swarm sizes
    treatment: {method: null}
    reference: {method: [well, ill]}
    over: [swarm.size]
    unit: swarm.size
    expect: greater
    holds: most
    label: "null vs {reference.method} at {swarm.size}"
    needs: [well, ill, null]
  - name: claim4
    claim: 4
    statement: with the method, Labella and Liu beat themselves without it (labella+null > labella, liu+null > liu)
    treatment: {method: [labella+null, liu+null]}
    reference: {method: [labella, liu]}
    over: [swarm.size]
    expect: greater
    holds: all
    label: "{reference.method} at {swarm.size}"
factor_effects:
  - name: claim3
    claim: 3
    statement: the gain over the baseline shrinks as the swarm grows but stays 2-3x
    treatment: {method: {best_of: [well, ill, null]}}
    reference: {method: baseline}
    factor: swarm.size
    gain: ratio
    within: [2, 3]
    trend: decreasing
    scale: log2
    needs: [baseline, well, ill, null]
