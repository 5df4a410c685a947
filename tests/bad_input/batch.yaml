# Batch files, batch command lines and batch folders: a located one-line error, exit 2, and a
# folder written by a different batch config or a different build refused with its results kept.
defaults:
  files:
    base.yaml: "swarm: {size: 4}\nstop: {time_limit_s: 30}\n"
    tiny.yaml: "base: base.yaml\nrun: {stop: {time_limit_s: 2}, swarm: {size: 2}}\nseeds: 2\n"
  absent: [out]
cases:
  - name: sweep_unknown_key
    files: {x.yaml: "base: base.yaml\nsweep:\n  swarm.sizes: [2, 4]\n"}
    run: [batch, x.yaml, -o, out]
    message: "x.yaml:3:3: swarm.sizes: unknown key"
  - name: zip_empty_list
    files: {x.yaml: "base: base.yaml\nsweep:\n  zip: []\n"}
    run: [batch, x.yaml, -o, out]
    message: "x.yaml:3:8: sweep.zip: expected a mapping of key paths to equal-length lists, or a list of them (got an empty list)"
  - name: zip_mismatch
    files: {x.yaml: "base: base.yaml\nsweep:\n  zip: {adaptive.EL_init: [0.2, 0.3], adaptive.C_init: [0.5, 0.4, 0.3]}\n"}
    run: [batch, x.yaml, -o, out]
    message: "x.yaml:3:56: sweep.zip.adaptive.C_init: zipped lists differ in length (got 3, expected 2"
  - name: name_with_a_newline  # it would end the Slurm script's #SBATCH line and run as a command
    files: {x.yaml: "name: \"x\\ntouch pwned\"\nbase: base.yaml\n"}
    run: [slurm, x.yaml, --array, "1", -o, out]
    message: "x.yaml:1:7: name: expected at most 100 letters, digits, _ . + or - (got \"x\\ntouch pwned\")"
    absent: [out, pwned]
  - name: name_with_a_space
    files: {x.yaml: "name: my sweep\nbase: base.yaml\n"}
    run: [batch, x.yaml, -o, out]
    message: "x.yaml:1:7: name: expected at most 100 letters, digits, _ . + or - (got \"my sweep\")"
  - name: bad_seeds
    files: {x.yaml: "base: base.yaml\nseeds: -1\n"}
    run: [batch, x.yaml, -o, out]
    message: "x.yaml:2:8: seeds: expected a count or a list"
  - name: unknown_batch_key
    files: {x.yaml: "base: base.yaml\nseed: 3\n"}
    run: [batch, x.yaml, -o, out]
    message: "x.yaml:2:1: seed: unknown batch key"
  - name: swept_contradiction
    files: {x.yaml: "base: base.yaml\nsweep:\n  swarm.size: [4, 4000]\n"}
    run: [batch, x.yaml, -o, out]
    message: "x.yaml:3:19: swarm.size: more robots than fit in the arena (got 4000"
  - name: swept_out_of_range
    files: {x.yaml: "base: base.yaml\nsweep:\n  stop.time_limit_s: [30, 1e300]\n"}
    run: [batch, x.yaml, -o, out]
    message: "x.yaml:3:27: stop.time_limit_s: out of range (got 1e300"
  - name: duplicate_sweep_value
    files: {x.yaml: "base: base.yaml\nsweep:\n  swarm.size: [2, 4, 2]\n"}
    run: [batch, x.yaml, -o, out]
    message: "x.yaml:3:22: sweep.swarm.size: duplicate value in the sweep (got 2 twice)"
  - name: duplicate_seed
    files: {x.yaml: "base: base.yaml\nseeds: [0, 5, 5]\n"}
    run: [batch, x.yaml, -o, out]
    message: "x.yaml:2:15: seeds[2]: duplicate seed (got 5 twice)"
  - name: too_many_seeds
    files: {x.yaml: "base: base.yaml\nseeds: 100001\n"}
    run: [check, x.yaml]
    message: "x.yaml:2:8: seeds: expected a count or a list of non-negative integers (got 100001, expected at most 100000)"
  - name: too_many_runs
    files: {x.yaml: "base: base.yaml\nseeds: 1000\nsweep: {method: [baseline, null, well, ill, labella, liu, labella+null, liu+null], swarm.size: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]}\n"}
    run: [check, x.yaml]
    message: "x.yaml:3:8: sweep: too many runs (got 1000 seeds x 8 x 13 = 104000, expected at most 100000 per batch file)"
  - name: too_many_runs_overflow  # 20^16 runs would overflow a 64-bit count
    files:
      x.yaml: |
        base: base.yaml
        sweep:
          robot.speed: [0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.09, 0.1, 0.11, 0.12, 0.13, 0.14, 0.15, 0.16, 0.17, 0.18, 0.19, 0.2]
          robot.mass: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
          robot.height: [0.11, 0.12, 0.13, 0.14, 0.15, 0.16, 0.17, 0.18, 0.19, 0.2, 0.21, 0.22, 0.23, 0.24, 0.25, 0.26, 0.27, 0.28, 0.29, 0.3]
          robot.avoid_gain: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
          robot.heading_noise: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0]
          adaptive.w1: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
          adaptive.w2: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
          adaptive.w3: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
          adaptive.w1C: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
          adaptive.w2C: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
          adaptive.w3C: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
          labella.delta: [0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.09, 0.1, 0.11, 0.12, 0.13, 0.14, 0.15, 0.16, 0.17, 0.18, 0.19, 0.2]
          liu.step_v_s: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
          liu.step_f_s: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
          liu.step_nf_s: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
          physics.friction: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
    run: [check, x.yaml]
    message: "x.yaml:3:3: sweep: too many runs (got 1 seed x 20 x 20 x 20 x 20 x 20 x 20 x 20 x 20 x 20 x 20 x 20 x 20 x 20 x 20 x 20 x 20 = more than 100000"
  - name: too_many_video_selectors
    generate: {x.yaml: {prefix: "base: base.yaml\nvideos:\n", text: "  - {seed: 0}\n", repeat: 1001}}
    run: [check, x.yaml]
    message: "x.yaml:3:3: videos: too many selectors (got 1001, expected at most 1000)"
  - name: selector_matches_nothing
    files: {x.yaml: "base: base.yaml\nsweep: {method: [baseline, null]}\nvideos: [{method: well}]\n"}
    run: [check, x.yaml]
    message: "x.yaml:3:10: videos: selector matches no run of the batch"
  - name: bad_shard
    run: [batch, tiny.yaml, -o, out, --shard, 2/2]
    message: "--shard: bad shard (got \"2/2\", expected K/N with 0 <= K < N)"
  - name: long_shard  # once a crash: std::regex recursed once per character
    run: [batch, tiny.yaml, -o, out, --shard, "@REPEAT:1:100000@/2"]
    message: "--shard: bad shard (got \"111111111111111111111111111111111111111111111111111111111111... (100002 bytes)\""
  - name: bad_jobs
    run: [batch, tiny.yaml, -o, out, -j, "0"]
    message: "-j: expected a number of workers from 1 to 1024 (got \"0\")"
  - name: unknown_option
    run: [batch, tiny.yaml, -o, out, --frobnicate]
    message: "battswarm batch: unknown option '--frobnicate'"
  - name: overrides_on_a_batch  # apply to its base, but not to what seeds: sets
    run: [check, tiny.yaml, seed=1]
    message: "<override>:1:1: seed: the batch sets its seeds with seeds:"
  - name: slurm_bad_array
    run: [slurm, tiny.yaml, --array, zero]
    message: "--array: expected an integer >= 1 (got \"zero\")"
  - name: slurm_bad_time
    run: [slurm, tiny.yaml, --array, "2", -o, out, --time, 1h]
    message: "--time"
    absent: [out/slurm.sbatch]
  - name: slurm_long_time  # once a crash: std::regex recursed once per character
    run: [slurm, tiny.yaml, --array, "2", -o, out, --time, "1:@REPEAT:1:100000@x"]
    message: "--time: expected a Slurm time limit"
    absent: [out/slurm.sbatch]
  - name: merge_not_batch
    run: [merge, -o, out2, .]
    message: ".: not a batch folder (expected batch.yaml and manifest.csv)"
    absent: [out2]
  # folders written before: refused, and every result in them kept
  - name: folder_of_another_batch
    setup: [[batch, tiny.yaml, -o, done, -j, "1"]]
    after_setup: {tiny.yaml: "base: base.yaml\nrun: {stop: {time_limit_s: 3}, swarm: {size: 2}}\nseeds: 2\n"}
    run: [batch, tiny.yaml, -o, done]
    message: "done/batch.yaml: the folder holds a different batch (batch.yaml differs from tiny.yaml; use another -o folder)"
    unchanged: [done]
  - name: folder_of_another_version
    setup: [[batch, tiny.yaml, -o, done, -j, "1"]]
    after_setup:
      done/version.yaml: |
        # The build that started this batch folder: `battswarm batch` and `merge` take runs of this build only.
        battswarm_version: 0.0.9
        git_commit: 0123456789abcdef0123456789abcdef01234567
    run: [batch, tiny.yaml, -o, done, --resume]
    regex: "^done/version\\.yaml:2:1: battswarm_version: the folder holds runs of another build \\(got 0\\.0\\.9, expected [0-9.]+, this build's; resume with the build that started the folder, or use another -o folder\\)\n$"
    unchanged: [done/runs, done/runs.csv, done/manifest.csv, done/configs]
  - name: folder_of_another_commit
    setup: [[batch, tiny.yaml, -o, done, -j, "1"]]
    after_setup:
      done/version.yaml: |
        # The build that started this batch folder: `battswarm batch` and `merge` take runs of this build only.
        battswarm_version: @VERSION@
        git_commit: 0123456789abcdef0123456789abcdef01234567
    run: [batch, tiny.yaml, -o, done]
    regex: "^done/version\\.yaml:3:1: git_commit: the folder holds runs of another build \\(got 0123456789abcdef0123456789abcdef01234567, expected ([0-9a-f]{40}|unknown)"
    unchanged: [done/runs, done/runs.csv]
  - name: folder_without_version  # written before battswarm recorded its version
    setup: [[batch, tiny.yaml, -o, done, -j, "1"]]
    remove: [done/version.yaml]
    run: [batch, tiny.yaml, -o, done]
    message: "battswarm batch: done: the folder is not empty and holds no batch (no version.yaml written by battswarm); give a new or empty folder"
    unchanged: [done/runs, done/runs.csv]
  - name: merge_shards_of_two_builds
    setup: [[batch, tiny.yaml, -o, s0, --shard, 0/2], [batch, tiny.yaml, -o, s1, --shard, 1/2]]
    after_setup:
      s1/version.yaml: |
        battswarm_version: 0.0.9
    run: [merge, -o, merged, s0, s1]
    message: "s1/version.yaml:1:1: battswarm_version: the folder holds runs of another build (got 0.0.9, expected "
    absent: [merged]
    unchanged: [s0, s1]
  - name: merge_shard_without_version
    setup: [[batch, tiny.yaml, -o, s0, --shard, 0/2], [batch, tiny.yaml, -o, s1, --shard, 1/2]]
    remove: [s1/version.yaml]
    run: [merge, -o, merged, s0, s1]
    message: "s1/version.yaml:1:1: no such file: the folder was written by a battswarm that recorded no version"
    absent: [merged]
