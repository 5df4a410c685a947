name: z
base: base.yaml
sweep:
  zip: [{adaptive.EL_init: [0.2, 0.3], adaptive.C_init: [0.6, 0.5]}]
  swarm.size: [2, 4]
seeds: [0, 7]
videos: [{swarm.size: 2, seed: 7}]
