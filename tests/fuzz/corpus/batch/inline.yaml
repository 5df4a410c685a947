run: {stop: {time_limit_s: 100}, render: {dir: out}}
sweep: {render.frames_at_s: [[1], [2, 3]], method: [baseline, "null"]}
seeds: 2
