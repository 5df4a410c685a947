# Batch folders: a folder is taken as one only by its own version.yaml (never because it holds
# configs/ or runs/ or names with ".tmp-"), and whatever it holds is checked against the batch
# before it is trusted: a refusal is one line, exit 2, with the folder left as it was.
defaults:
  files:
    base.yaml: "swarm: {size: 4}\nstop: {time_limit_s: 30}\n"
    tiny.yaml: "base: base.yaml\nrun: {stop: {time_limit_s: 2}, swarm: {size: 2}}\nseeds: 2\n"
    # a batch folder's two CSVs as `battswarm batch` wrote them (base.yaml, seeds: 2)
    done/runs.csv: |
      run_id,status,method,swarm_size,seed,ticks,sim_seconds,stop_reason,resources_collected,energy_used,energy_left,energy_in,eta,eta_prime,robots_lost,robots_retired,rounds
      seed=0,ok,baseline,2,0,10,2.000000,time_limit,0,0.0050000000000000001,1.9950000000000001,2,0,0,0,0,0
      seed=1,ok,baseline,2,1,10,2.000000,time_limit,0,0.0050000000000000001,1.9950000000000001,2,0,0,0,0,0
    done/manifest.csv: "run_id,seed\nseed=0,0\nseed=1,1\n"
  absent: [out]
cases:
  # the issue's case: a project folder with configs/ and files named like temporaries
  - name: project_folder_with_configs
    files: {proj/thesis.tmp-v2.tex: "\\begin{document}\n", proj/configs/old.tmp-1.yaml: "seed: 1\n", proj/runs/notes.txt: "x\n"}
    run: [batch, tiny.yaml, -o, proj]
    message: "battswarm batch: proj: the folder is not empty and holds no batch (no version.yaml written by battswarm); give a new or empty folder"
    unchanged: [proj]
    absent: [proj/version.yaml, proj/.battswarm.lock, proj/batch.yaml]
  - name: the_working_folder  # `batch x.yaml -o .` in a project folder
    files: {notes.tmp-3.md: "mine\n"}
    run: [batch, tiny.yaml, -o, .]
    message: "battswarm batch: .: the folder is not empty and holds no batch"
    unchanged: [tiny.yaml, base.yaml, notes.tmp-3.md, done]
    absent: [version.yaml, runs, configs, .battswarm.lock, manifest.csv]
  - name: a_version_yaml_of_the_user
    files: {proj/version.yaml: "version: 2\n"}
    run: [batch, tiny.yaml, -o, proj]
    message: "battswarm batch: proj: the folder is not empty and holds no batch"
    unchanged: [proj]
    absent: [proj/runs, proj/.battswarm.lock]
  - name: out_is_a_file  # bad input, as `run -o A_FILE` is
    run: [batch, tiny.yaml, -o, base.yaml]
    message: "battswarm batch: base.yaml: not a folder; give a folder for -o"
    unchanged: [base.yaml]
  - name: reuse_a_folder_with_runs_only
    dirs: [old/runs/seed=0]
    run: [batch, tiny.yaml, -o, out, --reuse, old]
    message: "battswarm batch: --reuse old: not a batch folder (no version.yaml written by battswarm in it)"
  # a resume takes nothing found in the folder on trust
  - name: resume_over_a_run_of_another_config
    setup: [[batch, tiny.yaml, -o, b, -j, "1"]]
    after_setup: {b/runs/seed=1/config.yaml: "seed: 1\n"}
    run: [batch, tiny.yaml, -o, b, --resume]
    message: "battswarm batch: b/runs/seed=1/config.yaml:2:1: not this batch's config for the run (got the end of the file, expected \"method: baseline\"); delete b/runs/seed=1 to run it again"
    unchanged: [b]
  - name: resume_over_a_run_without_its_config
    setup: [[batch, tiny.yaml, -o, b, -j, "1"]]
    remove: [b/runs/seed=0/config.yaml]
    run: [batch, tiny.yaml, -o, b]
    message: "battswarm batch: b/runs/seed=0/config.yaml: missing; delete b/runs/seed=0 to run it again"
    unchanged: [b]
  - name: resume_after_the_base_changed  # the same batch.yaml and manifest, other resolved configs
    setup: [[batch, tiny.yaml, -o, b, -j, "1"]]
    after_setup: {base.yaml: "swarm: {size: 4}\nstop: {time_limit_s: 30}\nrobot: {speed: 0.2}\n"}
    remove: [b/runs/seed=1]
    run: [batch, tiny.yaml, -o, b, --resume]
    message: "battswarm batch: b/resolved.sha256: the folder's runs were made from other resolved configs (a base file, or a default, changed since the batch was started; use another -o folder)"
    unchanged: [b]
  # report and plot count only the manifest's runs, with the manifest's values
  - name: report_row_not_in_the_manifest
    after_setup: {done/manifest.csv: "run_id,seed\nseed=0,0\n"}
    run: [report, done]
    message: "battswarm report: done/runs.csv:3: column 'run_id': run_id 'seed=1' is not in done/manifest.csv (a row of another batch?)"
    absent: [done/report.md]
  - name: plot_row_not_in_the_manifest
    after_setup: {done/manifest.csv: "run_id,seed\nseed=0,0\nseed=7,7\n"}
    run: [plot, done]
    message: "battswarm plot: done/runs.csv:3: column 'run_id': run_id 'seed=1' is not in done/manifest.csv (a row of another batch?)"
    absent: [done/figures]
  - name: report_seed_not_the_manifests
    after_setup: {done/manifest.csv: "run_id,seed\nseed=0,0\nseed=1,5\n"}
    run: [report, done]
    message: "battswarm report: done/runs.csv:3: column 'seed': not what done/manifest.csv:3: column 'seed' plans for run 'seed=1' (got \"1\", expected \"5\")"
    absent: [done/report.md]
  - name: report_swept_value_not_the_manifests
    files:
      done/runs.csv: |
        run_id,status,swarm.size,method,swarm_size,seed,ticks,sim_seconds,stop_reason,resources_collected,energy_used,energy_left,energy_in,eta,eta_prime,robots_lost,robots_retired,rounds
        "swarm.size=2,seed=0",ok,2,baseline,2,0,10,2.000000,time_limit,0,0.005,1.995,2,0,0,0,0,0
        "swarm.size=3,seed=0",ok,2,baseline,2,0,10,2.000000,time_limit,0,0.005,1.995,2,0,0,0,0,0
      done/manifest.csv: "run_id,swarm.size,seed\n\"swarm.size=2,seed=0\",2,0\n\"swarm.size=3,seed=0\",3,0\n"
    run: [report, done]
    message: "battswarm report: done/runs.csv:3: column 'swarm.size': not what done/manifest.csv:3: column 'swarm.size' plans for run 'swarm.size=3,seed=0' (got \"2\", expected \"3\")"
    absent: [done/report.md]
