# `battswarm slurm` and `merge`: a string that cannot go into the job script refused with one line
# and nothing written; folders neither may write into; shards resolved differently; what a merge's
# output already holds checked, not kept.
defaults:
  files:
    base.yaml: "swarm: {size: 2}\nstop: {time_limit_s: 2}\n"
    tiny.yaml: "base: base.yaml\nseeds: 2\n"
  absent: [pwned]
cases:
  - name: slurm_out_with_a_newline  # it would end the #SBATCH line and run as a command
    run: [slurm, tiny.yaml, --array, "2", -o, "x\ntouch pwned\n#"]
    regex: "^battswarm slurm: the output folder \\(-o\\) cannot go into an #SBATCH line \\(got \"/.*/x\\\\ntouch pwned\\\\n#\", expected only letters, digits and _ \\. / \\+ , : = -, and no - first\\)\n$"
    absent: ["x\ntouch pwned\n#", pwned]
  - name: slurm_out_with_a_carriage_return
    run: [slurm, tiny.yaml, --array, "2", -o, "x\rtouch pwned"]
    message: "x\\rtouch pwned\", expected only letters"
    absent: ["x\rtouch pwned"]
  - name: slurm_out_with_a_space  # #SBATCH --chdir= would stop at it
    run: [slurm, tiny.yaml, --array, "2", -o, "out dir"]
    message: "/out dir\", expected only letters, digits"
    absent: [out dir]
  - name: slurm_out_with_a_percent  # Slurm expands % in --output
    run: [slurm, tiny.yaml, --array, "2", -o, "out%j"]
    message: "cannot go into an #SBATCH line"
    absent: ["out%j"]
  - name: slurm_out_with_a_command
    run: [slurm, tiny.yaml, --array, "2", -o, "$(touch pwned)"]
    message: "cannot go into an #SBATCH line"
    absent: ["$(touch pwned)"]
  - name: slurm_default_out_of_a_file_named_with_a_newline
    files: {"x\ntouch pwned\n#.yaml": "base: base.yaml\nseeds: 2\n"}
    run: [slurm, "x\ntouch pwned\n#.yaml", --array, "1"]
    message: "/out/x\\ntouch pwned\\n#\", expected only letters"
    absent: [out]
  - name: slurm_into_a_run_folder
    setup: [[run, base.yaml, -o, r]]
    run: [slurm, tiny.yaml, --array, "2", -o, r]
    regex: "^battswarm slurm: /.*/r: the folder is not empty and holds no batch"
    unchanged: [r]
  - name: slurm_array_changed_under_its_shards
    setup: [[slurm, tiny.yaml, --array, "2", -o, cl]]
    run: [slurm, tiny.yaml, --array, "3", -o, cl]
    message: "/cl/slurm.sbatch lays the batch out in 2 shards (got --array 3, expected 2"
    unchanged: [cl]
  - name: slurm_over_a_folder_of_an_edited_batch
    setup: [[slurm, tiny.yaml, --array, "2", -o, cl]]
    after_setup: {base.yaml: "swarm: {size: 3}\nstop: {time_limit_s: 2}\n"}
    run: [slurm, tiny.yaml, --array, "2", -o, cl]
    message: "/cl/resolved.sha256: the folder holds this batch resolved to other configs (did its base change since?); use another -o folder"
    unchanged: [cl]
  - name: merge_into_a_run_folder
    setup: [[slurm, tiny.yaml, --array, "1", -o, cl], [run, base.yaml, -o, r]]
    run: [merge, -o, r, cl/shard-0]
    regex: "^battswarm merge: r: not a batch folder \\(it holds [a-z_.]+, which is no shard given to merge\\); name a new or empty folder, or one of this batch, with -o OUT\n$"
    unchanged: [r]
  - name: merge_into_root
    setup: [[slurm, tiny.yaml, --array, "1", -o, cl]]
    run: [merge, -o, /, cl/shard-0]
    regex: "^battswarm merge: /: not a batch folder \\(it holds "
  - name: merge_into_a_file
    setup: [[slurm, tiny.yaml, --array, "1", -o, cl]]
    files: {notes.txt: "mine\n"}
    run: [merge, -o, notes.txt, cl/shard-0]
    message: "battswarm merge: notes.txt: not a folder; name a new or empty folder"
    unchanged: [notes.txt]
  - name: merge_shard_absent
    run: [merge, -o, m, nowhere]
    message: "battswarm merge: nowhere: no such folder (expected a shard folder written by battswarm batch)"
    absent: [m]
  - name: merge_shard_empty
    dirs: [empty]
    run: [merge, -o, m, empty]
    message: "battswarm merge: empty: the folder is empty (expected a shard folder written by battswarm batch)"
    absent: [m]
  - name: merge_shards_of_one_text_with_different_bases
    files:
      A/base.yaml: "swarm: {size: 2}\nstop: {time_limit_s: 2}\n"
      B/base.yaml: "swarm: {size: 6}\nstop: {time_limit_s: 2}\n"
      A/b.yaml: "base: base.yaml\nseeds: 2\n"
      B/b.yaml: "base: base.yaml\nseeds: 2\n"
    setup: [[slurm, A/b.yaml, --array, "2", -o, ca], [slurm, B/b.yaml, --array, "2", -o, cb]]
    run: [merge, -o, m, ca/shard-0, cb/shard-1]
    message: "battswarm merge: cb/shard-1/resolved.sha256 differs from ca/shard-0/resolved.sha256: the batch resolved to other configs"
    absent: [m]
    unchanged: [ca, cb]
  - name: merge_output_of_other_configs
    files:
      A/base.yaml: "swarm: {size: 2}\nstop: {time_limit_s: 2}\n"
      B/base.yaml: "swarm: {size: 6}\nstop: {time_limit_s: 2}\n"
      A/b.yaml: "base: base.yaml\nseeds: 2\n"
      B/b.yaml: "base: base.yaml\nseeds: 2\n"
    setup: [[slurm, A/b.yaml, --array, "2", -o, ca], [slurm, B/b.yaml, --array, "2", -o, cb]]
    run: [merge, -o, ca, cb/shard-1]
    message: "battswarm merge: ca/resolved.sha256 differs from the merged folders' resolved.sha256"
    unchanged: [ca]
  - name: merge_output_config_left_empty  # as a full disk once left it: refused, not kept
    setup: [[slurm, tiny.yaml, --array, "1", -o, cl], [batch, tiny.yaml, -o, cl/shard-0, --shard, 0/1, -j, "1"], [merge, -o, m, cl/shard-0]]
    after_setup: {m/configs/000001.yaml: ""}
    run: [merge, -o, m, cl/shard-0]
    message: "battswarm merge: m/configs/000001.yaml differs from cl/shard-0/configs/000001.yaml (expected the same resolved config; a file cut short? delete m/configs/000001.yaml and merge again)"
    unchanged: [m/runs, m/runs.csv, m/configs]
  - name: merge_shard_named_with_a_newline  # the message stays one line
    run: [merge, -o, m, "a\nb"]
    message: "battswarm merge: a\\nb: no such folder (expected a shard folder written by battswarm batch)"
    absent: [m]
