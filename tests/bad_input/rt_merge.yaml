# `battswarm merge` of inputs that do not make one batch: a folder twice, shards of different
# layouts or the same shard twice, a manifest cut short against its resolved.sha256.
defaults:
  files:
    base.yaml: "swarm: {size: 2}\nstop: {time_limit_s: 2}\n"
    tiny.yaml: "base: base.yaml\nseeds: 4\n"
  setup:
    - [batch, tiny.yaml, --shard, 0/2, -o, s0, -j, "1"]
    - [batch, tiny.yaml, --shard, 1/2, -o, s1, -j, "1"]
  absent: [m]
  unchanged: [s0, s1]
cases:
  - name: merge_the_same_shard_twice
    run: [merge, -o, m, s0, s1, s1]
    message: "battswarm merge: s1 and s1 are the same folder (expected each shard once)"
  - name: merge_the_same_shard_by_another_path
    run: [merge, -o, m, s0, s1, ./s1/]
    message: "battswarm merge: s1 and ./s1/ are the same folder"
  - name: merge_shards_of_two_layouts
    setup:
      - [batch, tiny.yaml, --shard, 0/2, -o, s0, -j, "1"]
      - [batch, tiny.yaml, --shard, 1/2, -o, s1, -j, "1"]
      - [batch, tiny.yaml, --shard, 1/3, -o, t1, -j, "1"]
    run: [merge, -o, m, s0, s1, t1]
    message: "battswarm merge: s0 (shard 0/2) and t1 (shard 1/3) are shards of different --shard layouts"
  - name: merge_a_manifest_cut_short
    setup: [[batch, tiny.yaml, --shard, 0/2, -o, s0, -j, "1"]]
    after_setup: {s0/manifest.csv: "run_id,seed\nseed=0,0\n"}
    unchanged: [s0]
    run: [merge, -o, m, s0]
    message: "battswarm merge: s0/manifest.csv: 1 run, but s0/resolved.sha256 records 4 resolved run configs"
