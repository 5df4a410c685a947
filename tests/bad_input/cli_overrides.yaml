# Overrides on a batch, `run -m` (a batch without a file) and the base search path: a located
# one-line error, exit 2, nothing written; a resume with other overrides refused, its folder kept.
defaults:
  files:
    base.yaml: "swarm: {size: 2}\nstop: {time_limit_s: 2}\noutput: {trajectory: false}\n"
    tiny.yaml: "base: base.yaml\nsweep:\n  method: [null, baseline]\nseeds: 2\n"
  absent: [out]
cases:
  - name: override_of_a_swept_key
    run: [batch, tiny.yaml, method=null, -o, out]
    message: "<override>:1:1: method: the batch sweeps method, so an override of the base would be replaced in every run (expected a key the sweep does not set)"
  - name: override_of_a_key_in_a_swept_section
    files: {x.yaml: "base: base.yaml\nsweep:\n  adaptive: [{EL_init: 0.2}, {EL_init: 0.3}]\n"}
    run: [batch, x.yaml, adaptive.C_init=0.5, -o, out]
    message: "<override>:1:1: adaptive.C_init: the batch sweeps adaptive, so an override"
  - name: override_of_the_seed_beside_seeds
    run: [batch, tiny.yaml, seed=4, -o, out]
    message: "<override>:1:1: seed: the batch sets its seeds with seeds:, so seed= would be replaced in every run"
  - name: override_bad_value
    run: [batch, tiny.yaml, swarm.size=abc, -o, out]
    message: "<override>:1:12: swarm.size: expected an integer"
  - name: override_unknown_key
    run: [batch, tiny.yaml, swarm.sise=3, -o, out]
    regex: "^<override>:1:1: swarm.sise: unknown key .*did you mean swarm.size\\?"
  - name: override_on_check
    run: [check, tiny.yaml, stop.time_limit_s=-1]
    message: "<override>:1:19: stop.time_limit_s: out of range (got -1, expected a value in [0.001, 1000000])"
  - name: resume_with_other_overrides
    setup: [[batch, tiny.yaml, stop.time_limit_s=1, -o, out, -j, "1"]]
    run: [batch, tiny.yaml, stop.time_limit_s=2, -o, out]
    message: "out/batch.yaml: the folder holds a different batch (batch.yaml differs from tiny.yaml with these overrides; use another -o folder)"
    unchanged: [out]
    absent: []
  - name: resume_without_the_overrides
    setup: [[batch, tiny.yaml, stop.time_limit_s=1, -o, out, -j, "1"]]
    run: [batch, tiny.yaml, -o, out, --resume]
    message: "out/batch.yaml: the folder holds a different batch (batch.yaml differs from tiny.yaml; use another -o folder)"
    unchanged: [out]
    absent: []
  - name: overrides_beside_a_recorded_list
    setup: [[batch, tiny.yaml, stop.time_limit_s=1, -o, out, -j, "1"]]
    run: [batch, out/batch.yaml, swarm.size=3, -o, out2]
    message: "out/batch.yaml:6:1: overrides: the file already lists overrides"
    unchanged: [out]
    absent: [out2]
  - name: overrides_on_a_flow_style_batch
    files: {x.yaml: "{base: base.yaml, sweep: {method: [null, baseline]}}\n"}
    run: [batch, x.yaml, swarm.size=3, -o, out]
    message: "x.yaml:1:1: overrides need a batch file in block style, to be recorded in it (got a {...} mapping)"
  - name: file_overrides_not_a_list
    files: {x.yaml: "base: base.yaml\noverrides: seed=1\n"}
    run: [batch, x.yaml, -o, out]
    message: "x.yaml:2:12: overrides: expected a list of key.path=value texts (got \"seed=1\")"
  - name: file_override_without_a_value
    files: {x.yaml: "base: base.yaml\noverrides: [seed]\n"}
    run: [batch, x.yaml, -o, out]
    message: "x.yaml:2:13: overrides[0]: expected a key.path=value override (got \"seed\")"
  - name: file_override_bad_value
    files: {x.yaml: "base: base.yaml\noverrides: [swarm.size=abc]\n"}
    run: [batch, x.yaml, -o, out]
    message: "x.yaml:2:24: swarm.size: expected an integer"
  - name: missing_base_names_every_place
    files: {b.yaml: "base: nope.yaml\nsweep: {method: [null]}\n"}
    run: [check, b.yaml]
    message: "b.yaml:1:7: base: no such run config file (got \"nope.yaml\", looked in ./nope.yaml, @SRC@/configs/nope.yaml; BATTSWARM_CONFIG_PATH adds folders)"
  - name: missing_absolute_base
    files: {b.yaml: "base: /nonexistent/nope.yaml\n"}
    run: [check, b.yaml]
    message: "b.yaml:1:7: base: no such run config file (got \"/nonexistent/nope.yaml\")"
  - name: multirun_without_a_sweep
    run: [run, base.yaml, -m, seed=1]
    message: "<override>:1:1: -m needs at least one swept override key=a,b (got only fixed ones)"
  - name: multirun_sweeps_the_seed
    run: [run, base.yaml, -m, "seed=1,2"]
    message: "<override>:1:1: seed: seeds are swept by seeds=N or --seeds N (got \"seed=1,2\")"
  - name: multirun_bad_value
    run: [run, base.yaml, -m, "method=null,baseline", "swarm.size=4,x"]
    message: "<override>:2:14: swarm.size: expected an integer"
  - name: multirun_empty_value
    run: [run, base.yaml, -m, "method=null,"]
    message: "<override>:1:13: method: an empty value in the sweep (got \"method=null,\")"
  - name: multirun_key_twice
    run: [run, base.yaml, -m, "method=null,baseline", "method=well,ill"]
    message: "<override>:2:1: method: key swept twice (expected each key once)"
  - name: multirun_bad_seeds
    run: [run, base.yaml, -m, "method=null,baseline", seeds=0]
    message: "battswarm run: --seeds: expected a count of seeds from 1 to 100000 (got \"0\")"
  - name: multirun_of_a_batch_file
    run: [run, tiny.yaml, -m, "method=null,baseline"]
    message: "tiny.yaml:1:1: base: a batch key: this is a batch file, not a run config"
  - name: multirun_with_force
    run: [run, base.yaml, -m, "method=null,baseline", --force]
    message: "battswarm run: --force and --quiet are for one run, not with -m"
  - name: multirun_bad_jobs
    run: [run, base.yaml, -m, "method=null,baseline", -j, "0", -o, out]
    message: "battswarm run: -j: expected a number of workers from 1 to 1024 (got \"0\")"
  - name: batch_flag_without_multirun
    run: [run, base.yaml, --seeds, "2"]
    message: "battswarm run: --seeds is for a multirun (-m); one run takes -o, --force, --quiet"
  - name: multirun_resume_with_other_fixed_overrides
    setup: [[run, base.yaml, -m, "method=null,baseline", -o, out, -j, "1"]]
    run: [run, base.yaml, -m, "method=null,baseline", stop.time_limit_s=1, -o, out]
    message: "out/batch.yaml: the folder holds a different batch (batch.yaml differs from the batch this run -m command makes; use another -o folder)"
    unchanged: [out]
    absent: []
  - name: multirun_empty_seeds
    run: [run, base.yaml, -m, "method=null,baseline", seeds=]
    message: "battswarm run: --seeds: expected a count of seeds from 1 to 100000 (got \"\")"
