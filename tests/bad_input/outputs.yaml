# Outputs written at a path the user names replace only what battswarm wrote there before: a
# report replaces an earlier report (its first line says so), never a user's file.
defaults:
  files:
    base.yaml: "swarm: {size: 2}\nstop: {time_limit_s: 2}\noutput: {timeseries: false, rounds: false}\n"
    tiny.yaml: "base: base.yaml\nseeds: 2\n"
cases:
  - name: report_o_a_users_file
    setup: [[batch, tiny.yaml, -o, done, -j, "1"]]
    after_setup: {thesis.md: "# My thesis\n\nchapter one\n"}
    run: [report, done, -o, thesis.md]
    message: "battswarm report: thesis.md: exists and is not a battswarm report, so it is not replaced; give another -o FILE or remove it"
    unchanged: [thesis.md]
    absent: [done/report.md]
  - name: report_o_a_folder
    setup: [[batch, tiny.yaml, -o, done, -j, "1"]]
    dirs: [notes.md]
    run: [report, done, -o, notes.md]
    message: "battswarm report: notes.md: exists and is not a file; give another -o FILE"
  - name: report_over_a_users_report_md
    setup: [[run, base.yaml, -o, r]]
    after_setup: {r/report.md: "my own notes on this run\n"}
    run: [report, r]
    message: "battswarm report: r/report.md: exists and is not a battswarm report, so it is not replaced"
    unchanged: [r/report.md]
  - name: report_replaces_its_own_report
    setup: [[run, base.yaml, -o, r], [report, r]]
    run: [report, r]
    exit: 0
    message: "wrote r/report.md"
  # run --force replaces a run's folder whole: only one that holds nothing but what battswarm writes
  - name: force_over_a_run_with_a_users_file
    setup: [[run, base.yaml, -o, r]]
    after_setup: {r/notes.txt: "my notes\n"}
    run: [run, base.yaml, -o, r, --force]
    message: "battswarm run: r: --force replaces only an earlier run's folder, holding only what battswarm writes there, and this one holds r/notes.txt; remove it yourself or give another folder"
    unchanged: [r]
  - name: force_over_a_folder_with_a_copied_provenance
    setup: [[run, base.yaml, -o, r]]
    after_setup: {proj/provenance.json: "{\n  \"kind\": \"run\"\n}\n", proj/thesis.tex: "chapter\n"}
    run: [run, base.yaml, -o, proj, --force]
    message: "and this one holds proj/thesis.tex; remove it yourself"
    unchanged: [proj]
  - name: force_over_a_run_with_a_users_folder
    setup: [[run, base.yaml, -o, r]]
    after_setup: {r/figures/mine/data.txt: "x\n"}
    run: [run, base.yaml, -o, r, --force]
    message: "and this one holds r/figures/mine; remove it yourself"
    unchanged: [r]
  - name: force_over_a_run_with_its_report_and_figures
    files: {full.yaml: "swarm: {size: 2}\nstop: {time_limit_s: 2}\n"}
    setup: [[run, full.yaml, -o, r], [report, r], [plot, r]]
    run: [run, full.yaml, -o, r, --force, --quiet]
    exit: 0
    lines: 0
  - name: batch_too_many_workers
    run: [batch, tiny.yaml, -o, out, -j, "100000"]
    message: "battswarm batch: -j: expected a number of workers from 1 to 1024 (got \"100000\")"
    absent: [out]
  - name: slurm_too_many_workers
    run: [slurm, tiny.yaml, --array, "2", -o, out, -j, "5000"]
    message: "battswarm slurm: -j: expected a number of workers from 1 to 1024 (got 5000)"
    absent: [out]
  # render.dir other than the run's own folder holds videos and stills only: a user's video.mp4
  # among their files, or another run's, is never replaced
  - name: render_dir_a_users_folder
    files: {t.yaml: "swarm: {size: 2}\nstop: {time_limit_s: 3}\noutput: {trajectory: true}\nrender: {stride_s: 1}\n"}
    setup: [[run, t.yaml, -o, r]]
    after_setup: {mine/video.mp4: "my holiday video\n", mine/notes.txt: "notes\n"}
    run: [render, r, video=true, width=64, height=64, dir=../mine]
    exit: 1
    regex: "mine: render.dir holds .*mine/notes.txt, which a render does not write; give render.dir a new folder or one of videos and stills only"
    unchanged: [mine]
  - name: render_dir_another_run
    files: {t.yaml: "swarm: {size: 2}\nstop: {time_limit_s: 3}\noutput: {trajectory: true}\nrender: {stride_s: 1, video: true, width: 64, height: 64}\n"}
    setup: [[run, t.yaml, -o, r], [run, t.yaml, -o, r2, seed=5]]
    run: [render, r, dir=../r2]
    exit: 1
    regex: "r2: render.dir holds .*r2/"
    unchanged: [r2]
  - name: slurm_batch_from_a_pipe
    dirs: [fifo.yaml]
    run: [slurm, fifo.yaml, --array, "2", -o, out]
    message: "battswarm slurm: fifo.yaml: not a regular file (the array's tasks read the batch file again when they run; give a file)"
    absent: [out]
