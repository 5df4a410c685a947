# `battswarm merge` and `batch --resume` of results that are not this batch's own: a lone shard
# whose manifest rows were edited in place, a runs/ entry no manifest row names, a resolved
# record without its manifest line, a run whose provenance names no build.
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
  - name: merge_a_lone_shard_with_an_edited_manifest_row
    setup: [[batch, tiny.yaml, --shard, 0/2, -o, s0, -j, "1"]]
    after_setup: {s0/manifest.csv: "run_id,seed\nseed=0,0\nseed=1,1\nseed=2,5\nseed=3,3\n"}
    unchanged: [s0]
    run: [merge, -o, m, s0]
    message: "battswarm merge: s0/manifest.csv does not hash to the manifest.csv line of s0/resolved.sha256 (a row edited since the batch wrote it"
  - name: merge_a_run_folder_no_manifest_row_names
    dirs: [s1/runs/seed=9]
    run: [merge, -o, m, s0, s1]
    message: "battswarm merge: s1/runs/seed=9: no run of the folder's manifest.csv has this name (expected only the batch's own runs in runs/; move it out and merge again)"
  - name: merge_a_resolved_record_without_its_manifest_line
    after_setup:
      s0/resolved.sha256: "0000000000000000000000000000000000000000000000000000000000000000  manifest and 4 resolved run configs\n"
      s1/resolved.sha256: "0000000000000000000000000000000000000000000000000000000000000000  manifest and 4 resolved run configs\n"
    run: [merge, -o, m, s0, s1]
    message: "battswarm merge: s0/resolved.sha256: not a record battswarm batch wrote"
  - name: resume_over_a_run_whose_provenance_names_no_build
    setup: [[batch, tiny.yaml, -o, w, -j, "1"]]
    after_setup: {w/runs/seed=2/provenance.json: "{\n  \"kind\": \"run\"\n}\n"}
    unchanged: [w]
    run: [batch, tiny.yaml, -o, w, -j, "1", --resume]
    message: "battswarm batch: w/runs/seed=2/provenance.json: names no build (expected the record battswarm run writes); delete w/runs/seed=2 to run it again"
