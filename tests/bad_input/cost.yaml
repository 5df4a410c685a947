# Inputs whose cost is bounded before the work starts: counts that do not fit the floor they are
# placed on, batches too large to expand, a setting swept in two places, analysis files too large
# to read. A located one-line error, exit 2, and nothing written.
defaults:
  files:
    base.yaml: "swarm: {size: 4}\nstop: {time_limit_s: 30}\n"
  absent: [out]
cases:
  # resources.on_field: the default band (1.2 x 5.6 m) takes 95 cubes of 0.1 m
  - name: resources_far_more_than_fit
    run: [run, base.yaml, -o, out, resources.on_field=100000]
    regex: "^<override>:1:\\d+: resources\\.on_field: more resources than fit on their floor \\(got 100000, expected at most 95: on_field\\*pi\\*\\(1\\.5\\*size\\)\\^2 <= the 6\\.72 m\\^2 they are drawn on\\)\n$"
  - name: resources_one_more_than_fit
    run: [check, base.yaml, resources.on_field=96]
    message: "<override>:1:20: resources.on_field: more resources than fit on their floor (got 96, expected at most 95"
  - name: resources_that_fit_pass
    run: [check, base.yaml, resources.on_field=95]
    exit: 0
    lines: 1
  - name: resources_larger_cubes_fit_fewer  # the size is the last key set: the error points at it
    files: {x.yaml: "resources: {on_field: 25, size: 0.3}\n"}
    run: [check, x.yaml]
    message: "x.yaml:1:33: resources.size: more resources than fit on their floor (got 25, expected at most 10:"
  - name: resources_in_one_tight_cluster
    files: {x.yaml: "resources: {distribution: clusters, clusters: 1, cluster_sigma: 0.05, on_field: 25}\n"}
    run: [check, x.yaml]
    message: "x.yaml:1:65: resources.cluster_sigma: more resources than fit on their floor (got 25, expected at most 1: on_field*pi*(1.5*size)^2 <= the 0.07069 m^2 they are drawn on)"
  - name: resources_powerlaw_heavy_head
    files: {x.yaml: "resources: {distribution: powerlaw, clusters: 50, powerlaw_exponent: 8, cluster_sigma: 0.2, on_field: 30}\n"}
    run: [check, x.yaml]
    message: "x.yaml:1:70: resources.powerlaw_exponent: more resources than fit on their floor (got 30, expected at most 16: on_field*pi*(1.5*size)^2 <= the 1.14 m^2 they are drawn on)"
  - name: resources_uniform_field
    files: {x.yaml: "resources: {distribution: uniform, on_field: 100000}\n"}
    run: [run, x.yaml, -o, out]
    message: "x.yaml:1:46: resources.on_field: more resources than fit on their floor (got 100000, expected at most 847: on_field*pi*(1.5*size)^2 <= the 59.92 m^2 they are drawn on)"
  # robots: start spots counted as placement lays them out
  - name: scatter_box_narrower_than_the_wall_margin
    files: {x.yaml: "swarm: {size: 2, placement: scatter, scatter_min: {x: 0, y: 1}, scatter_max: {x: 0.05, y: 5}}\n"}
    run: [run, x.yaml, -o, out]
    message: "x.yaml:1:78: swarm.scatter_max: more robots than start spots in the scatter box (got 2, expected at most 0: a lattice 2*radius+0.04 m apart, at least radius+0.02 m from the walls)"
  # a batch too large to expand: 100 000 runs of a base with 10 000 stills (about 8 GB)
  - name: batch_of_long_lists
    generate: {big.yaml: {prefix: "stop: {time_limit_s: 20000}\nrender: {frames_at_s: [", text: "1, ", repeat: 9999, suffix: "2]}\n"}}
    files: {x.yaml: "base: big.yaml\nseeds: 100000\n"}
    run: [check, x.yaml]
    # the per-run size is estimated from sizeof(BatchRun) too, which grows with the config's fields
    message: "big.yaml:2:23: render.frames_at_s: the batch's runs are too large to expand (got 100000 runs x about 81."
    regex: "kB = 8\\.1 GB; largest in a run: render\\.frames_at_s 80\\.0 kB; expected at most 1 GiB: fewer seeds or swept values, or shorter lists\\)"
  - name: batch_of_long_swept_lists
    generate: {x.yaml: {prefix: "base: base.yaml\nseeds: 50000\nsweep:\n  render.frames_at_s:\n  - [", text: "1, ", repeat: 9999, suffix: "2]\n  - [1]\n"}}
    run: [batch, x.yaml, -o, out]
    message: "x.yaml:4:3: render.frames_at_s: the batch's runs are too large to expand (got 100000 runs x about "
  - name: sweep_list_longer_than_a_batch
    generate: {x.yaml: {prefix: "base: base.yaml\nsweep:\n  stop.time_limit_s: [", text: "1, ", repeat: 100001, suffix: "2]\n"}}
    run: [check, x.yaml]
    message: "x.yaml:3:22: sweep.stop.time_limit_s: too many runs (got 100002 values, expected at most 100000 per batch file)"
  # one setting swept in two places
  - name: section_swept_beside_its_key
    files: {x.yaml: "base: base.yaml\nsweep:\n  arena.size_x: [12, 13]\n  arena: [{size_x: 12}]\n"}
    run: [batch, x.yaml, -o, out]
    message: "x.yaml:4:3: sweep.arena: a section swept beside one of its own keys (got arena.size_x and arena, expected each setting swept once)"
  - name: key_swept_beside_its_section
    files: {x.yaml: "base: base.yaml\nsweep:\n  robot: [{radius: 0.05}]\n  robot.radius: [0.05, 0.06]\n"}
    run: [check, x.yaml]
    message: "x.yaml:4:3: sweep.robot.radius: a section swept beside one of its own keys (got robot and robot.radius"
  - name: section_in_a_zip_beside_its_key
    files: {x.yaml: "base: base.yaml\nsweep:\n  zip: {arena: [{size_x: 12}, {size_x: 13}], arena.size_y: [6, 7]}\n"}
    run: [check, x.yaml]
    message: "x.yaml:3:46: sweep.arena.size_y: a section swept beside one of its own keys (got arena and arena.size_y"
  - name: section_across_zip_groups
    files: {x.yaml: "base: base.yaml\nsweep:\n  zip:\n    - {robot.radius: [0.05, 0.058]}\n    - {robot: [{radius: 0.05}, {radius: 0.06}]}\n"}
    run: [check, x.yaml]
    message: "x.yaml:5:8: sweep.robot: a section swept beside one of its own keys (got robot.radius and robot"
  - name: zip_key_beside_swept_section
    files: {x.yaml: "base: base.yaml\nsweep:\n  resources: [{size: 0.1}, {size: 0.05}]\n  zip: {resources.on_field: [10, 20]}\n"}
    run: [check, x.yaml]
    message: "x.yaml:4:9: sweep.resources.on_field: a section swept beside one of its own keys (got resources and resources.on_field"
  - name: selector_names_a_setting_twice
    files: {x.yaml: "base: base.yaml\nsweep: {swarm.size: [2, 4]}\nvideos: [{swarm: {size: 4}, swarm.size: 4}]\n"}
    run: [check, x.yaml]
    message: "x.yaml:3:29: videos[0].swarm.size: a selector names a setting twice (got swarm and swarm.size, expected a section or its keys, not both)"
  - name: videos_beside_a_swept_render_video
    files: {x.yaml: "base: base.yaml\nsweep: {render.video: [false, true]}\nvideos: [{seed: 0}]\n"}
    run: [check, x.yaml]
    message: "x.yaml:3:9: videos: videos: sets render.video, which the sweep sweeps too (got sweep.render.video, expected one of the two)"
  # files the analysis reads are refused above their size bound before they are read
  - name: study_provenance_too_large
    files:
      study/a/runs.csv: |
        run_id,status,method,swarm_size,seed,ticks,sim_seconds,stop_reason,resources_collected,energy_used,energy_left,energy_in,eta,eta_prime,robots_lost,robots_retired,rounds
        seed=0,ok,baseline,2,0,10,2.000000,time_limit,0,0.0050000000000000001,1.9950000000000001,2,0,0,0,0,0
      study/a/manifest.csv: "run_id,seed\nseed=0,0\n"
    generate: {study/a/provenance.json: {prefix: "{\"kind\": \"batch\", \"x\": \"", text: "padding padding ", repeat: 70000, suffix: "\"}\n"}}
    run: [report, study]
    message: "battswarm report: study/a/provenance.json: file too large (got 1120027 bytes, expected at most 1048576)"
    lines: 2  # the study's progress line, then the error
    absent: [study/study.md]
