base: base.yaml
seeds: [0, 5, 5]
videos: [{seed: 5}]
