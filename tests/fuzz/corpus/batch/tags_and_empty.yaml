name: !!str fig
base: base.yaml
run: {swarm: }
sweep:
  swarm.size: [2, !!int 3]
  adaptive: [{EL_init: 0.2}, {}]
seeds: !!int 2
videos:
  - {seed: !!int 0}
