# The command line's own errors: show --schema with what it does not take, completion for another
# shell, a verb without its file or folder, an unknown verb. Each one line in the one form
# `battswarm VERB: what is wrong (...)`, exit 2, nothing written.
defaults:
  files:
    base.yaml: "swarm: {size: 2}\nstop: {time_limit_s: 2}\n"
cases:
  - name: schema_with_a_config
    run: [show, --schema, base.yaml]
    message: "battswarm show: --schema takes no config, overrides or --keys (it describes every config)"
  - name: schema_with_keys
    run: [show, --schema, --keys]
    message: "battswarm show: --schema takes no config, overrides or --keys"
  - name: schema_on_check
    run: [check, --schema]
    regex: "^battswarm check: unknown option '--schema'"
  - name: completion_for_zsh
    run: [completion, zsh]
    message: "battswarm completion: expected the shell, bash (got 'zsh')"
  - name: completion_without_shell
    run: [completion]
    message: "battswarm completion: expected the shell, bash (got nothing)"
  - name: completion_two_shells
    run: [completion, bash, fish]
    message: "battswarm completion: expected the shell, bash (got 'bash' and more)"
  - name: check_without_file
    run: [check]
    message: "battswarm check: no config file given (usage: battswarm check CONFIG.yaml [key=value ...])"
  - name: show_without_file
    run: [show]
    message: "battswarm show: no config file given (usage: battswarm show CONFIG.yaml [key=value ...])"
  - name: run_without_file
    run: [run, --quiet]
    regex: "^battswarm run: no config file given \\(usage: battswarm run CONFIG\\.yaml "
    absent: [out]
  - name: merge_without_folders
    run: [merge, -o, m]
    message: "battswarm merge: no shard folders given (usage: battswarm merge [-o OUT] DIR...)"
    absent: [m]
  - name: slurm_without_batch
    run: [slurm, --array, "2"]
    regex: "^battswarm slurm: no batch file given \\(usage: battswarm slurm BATCH\\.yaml --array N "
  - name: render_without_folder
    run: [render]
    regex: "^battswarm render: no run folder given \\(usage: battswarm render RUN_DIR"
  - name: render_unknown_option
    run: [render, r, --fast]
    regex: "^battswarm render: unknown option '--fast' \\(see battswarm render --help\\)"
  - name: view_without_folder
    run: [view]
    regex: "^battswarm view: no run folder given \\(usage: battswarm view RUN_DIR"
  - name: unknown_verb_names_it
    run: [rnu, base.yaml]
    message: "battswarm rnu: unknown verb (expected one of run, check, show, batch, merge, slurm, plot, report, render, tune, view, completion; battswarm --help); did you mean run?"
  - name: unknown_verb_to_help
    run: [help, completoin]
    regex: "^battswarm help: unknown verb 'completoin' \\(expected one of .*completion\\); did you mean completion\\?\n"
