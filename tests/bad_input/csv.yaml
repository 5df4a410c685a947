# Truncated and garbled CSVs given to the analysis (`battswarm report`, `battswarm plot`): a
# located error (FILE:LINE), exit 2, in bounded time and memory: a CSV is read as it streams
# in and refused at its first bad byte or at a record over 1 MiB.
defaults:
  files:
    base.yaml: "swarm: {size: 2}\nstop: {time_limit_s: 2}\n"
    # a batch folder's two CSVs as `battswarm batch` wrote them (base.yaml, seeds: 2)
    done/runs.csv: |
      run_id,status,method,swarm_size,seed,ticks,sim_seconds,stop_reason,resources_collected,energy_used,energy_left,energy_in,eta,eta_prime,robots_lost,robots_retired,rounds
      seed=0,ok,baseline,2,0,10,2.000000,time_limit,0,0.0050000000000000001,1.9950000000000001,2,0,0,0,0,0
      seed=1,ok,baseline,2,1,10,2.000000,time_limit,0,0.0050000000000000001,1.9950000000000001,2,0,0,0,0,0
    done/manifest.csv: "run_id,seed\nseed=0,0\nseed=1,1\n"
  run: [report, done]
  absent: [done/report.md, done/figures]
cases:
  - name: runs_truncated
    truncate: {done/runs.csv: 10}
    message: "battswarm report: done/runs.csv:3: last line has no newline (truncated file?)"
    unchanged: [done/runs.csv]
  - name: good_folder_reports  # the folder above, untouched, is good input
    exit: 0
    message: "wrote done/report.md"
    absent: []
  - name: runs_cut_in_the_header
    truncate: {done/runs.csv: 290}
    regex: "^battswarm report: done/runs\\.csv:1: last line has no newline \\(truncated file\\?\\)\n$"
  - name: runs_binary
    files: {done/runs.csv: "run_id,status\nseed=0,ok\x00\x01\x02\n"}
    message: "battswarm report: done/runs.csv:2: binary data (byte 0x00 at column 10, expected CSV text)"
  - name: runs_not_utf8
    generate: {done/runs.csv: {hex: "72756e5f69642c737461747573ff0a"}}
    message: "battswarm report: done/runs.csv:1: not UTF-8 text (byte 0xff at column 14, expected CSV text)"
  - name: runs_one_100_mb_line
    generate: {done/runs.csv: {text: "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa", repeat: 1000000, suffix: "\n"}}
    message: "battswarm report: done/runs.csv:1: record longer than 1048576 bytes (expected CSV lines of at most 1 MiB; a garbled file?)"
  - name: runs_one_long_quoted_cell
    generate: {done/runs.csv: {prefix: "run_id,status\n\"", text: "x\n", repeat: 600000}}
    message: "battswarm report: done/runs.csv:2: record longer than 1048576 bytes"
  - name: runs_unterminated_quote
    files: {done/runs.csv: "run_id,status\n\"seed=0,ok\n"}
    message: "battswarm report: done/runs.csv:2: file ends inside a quoted cell (truncated file?)"
  - name: runs_stray_quote
    files: {done/runs.csv: "run_id,status\nse\"ed,ok\n"}
    message: "battswarm report: done/runs.csv:2: stray quote inside a cell"
  - name: runs_bare_carriage_return
    files: {done/runs.csv: "run_id,status\rseed=0,ok\n"}
    message: "battswarm report: done/runs.csv:1: bare carriage return"
  - name: runs_empty
    files: {done/runs.csv: ""}
    message: "battswarm report: done/runs.csv: empty file (no header)"
  - name: runs_blank_line
    files: {done/runs.csv: "run_id,status\n\n"}
    message: "battswarm report: done/runs.csv:2: empty line"
  - name: runs_wrong_header
    files: {done/runs.csv: "run_id,status,colour\nseed=0,ok,red\n"}
    message: "battswarm report: done/runs.csv:1: header is not run_id,status,<swept keys>,method,swarm_size"
  - name: runs_short_row
    files: {done/runs.csv: "run_id,status,method,swarm_size,seed,ticks,sim_seconds,stop_reason,resources_collected,energy_used,energy_left,energy_in,eta,eta_prime,robots_lost,robots_retired,rounds\nseed=0,ok,baseline,2,0\n"}
    message: "battswarm report: done/runs.csv:2: expected 17 cells, got 5 (row truncated; missing column 'ticks')"
  - name: runs_bad_number
    files: {done/runs.csv: "run_id,status,method,swarm_size,seed,ticks,sim_seconds,stop_reason,resources_collected,energy_used,energy_left,energy_in,eta,eta_prime,robots_lost,robots_retired,rounds\nseed=0,ok,baseline,2,0,25,5,time_limit,0,0.0125,1.9875,2,0,zero,0,0,0\n"}
    message: "battswarm report: done/runs.csv:2: column 'eta_prime': expected a number, got \"zero\""
  - name: runs_is_a_folder
    remove: [done/runs.csv]
    dirs: [done/runs.csv]
    message: "battswarm report: done/runs.csv: cannot open file (it is a folder)"
  - name: runs_unreadable
    mode: {done/runs.csv: "000"}
    as_user: nobody
    message: "battswarm report: done/runs.csv: cannot open file (Permission denied)"
  - name: manifest_binary
    files: {done/manifest.csv: "run_id,seed\n\x7fELF\x02\x01\n"}
    message: "battswarm report: done/manifest.csv:2: binary data (byte 0x7f at column 1, expected CSV text)"
  - name: plot_runs_truncated
    truncate: {done/runs.csv: 3}
    run: [plot, done]
    message: "battswarm plot: done/runs.csv:3: last line has no newline (truncated file?)"
  - name: missing_folder
    run: [report, nowhere]
    message: "battswarm report: nowhere: no such folder"
  # a run folder's CSVs, given to `battswarm plot RUN_DIR`
  - name: run_timeseries_binary
    setup: [[run, base.yaml, -o, r]]
    generate: {r/timeseries.csv: {hex: "7f454c4602010100"}}
    run: [plot, r]
    message: "battswarm plot: r/timeseries.csv:1: binary data (byte 0x7f at column 1, expected CSV text)"
    absent: [r/figures]
  - name: run_summary_truncated
    setup: [[run, base.yaml, -o, r]]
    truncate: {r/summary.csv: 4}
    run: [plot, r]
    message: "battswarm plot: r/summary.csv:2: last line has no newline (truncated file?)"
    absent: []
  - name: run_summary_no_row
    setup: [[run, base.yaml, -o, r]]
    after_setup: {r/summary.csv: "method,swarm_size\n"}
    run: [report, r]
    regex: "^battswarm report: r/summary\\.csv"
    absent: [r/report.md]
  # numbers that are not what the simulation writes: nan and inf, fractional or negative counts
  # and ids, times that go backwards; each a located line, and nothing written
  - name: runs_nan_ticks
    files: {done/runs.csv: "run_id,status,method,swarm_size,seed,ticks,sim_seconds,stop_reason,resources_collected,energy_used,energy_left,energy_in,eta,eta_prime,robots_lost,robots_retired,rounds\nseed=0,ok,baseline,2,0,nan,2,time_limit,0,0.005,1.995,2,0,0,0,0,0\n"}
    message: "battswarm report: done/runs.csv:2: column 'ticks': expected a non-negative integer, got \"nan\""
  - name: runs_inf_eta
    files: {done/runs.csv: "run_id,status,method,swarm_size,seed,ticks,sim_seconds,stop_reason,resources_collected,energy_used,energy_left,energy_in,eta,eta_prime,robots_lost,robots_retired,rounds\nseed=0,ok,baseline,2,0,10,2,time_limit,0,0.005,1.995,2,inf,0,0,0,0\n"}
    message: "battswarm report: done/runs.csv:2: column 'eta': expected a finite number, got \"inf\""
  - name: runs_nan_eta_prime
    files: {done/runs.csv: "run_id,status,method,swarm_size,seed,ticks,sim_seconds,stop_reason,resources_collected,energy_used,energy_left,energy_in,eta,eta_prime,robots_lost,robots_retired,rounds\nseed=0,ok,baseline,2,0,10,2,time_limit,0,0.005,1.995,2,0,NaN,0,0,0\n"}
    message: "battswarm report: done/runs.csv:2: column 'eta_prime': expected a finite number, got \"NaN\""
  - name: plot_runs_negative_seed
    files: {done/runs.csv: "run_id,status,method,swarm_size,seed,ticks,sim_seconds,stop_reason,resources_collected,energy_used,energy_left,energy_in,eta,eta_prime,robots_lost,robots_retired,rounds\nseed=0,ok,baseline,2,-1,10,2,time_limit,0,0.005,1.995,2,0,0,0,0,0\n"}
    run: [plot, done]
    message: "battswarm plot: done/runs.csv:2: column 'seed': expected a non-negative integer, got \"-1\""
  - name: runs_largest_seed_and_huge_number_report  # legitimately written values load
    files: {done/runs.csv: "run_id,status,method,swarm_size,seed,ticks,sim_seconds,stop_reason,resources_collected,energy_used,energy_left,energy_in,eta,eta_prime,robots_lost,robots_retired,rounds\nseed=0,ok,baseline,2,18446744073709551615,10,2,time_limit,0,0.005,1.995,2,0,1.7976931348623157e308,0,0,0\nseed=1,ok,baseline,2,1,10,2,time_limit,0,0.005,1.995,2,0,0,0,0,0\n", done/manifest.csv: "run_id,seed\nseed=0,18446744073709551615\nseed=1,1\n"}
    exit: 0
    message: "wrote done/report.md"
    absent: []
  - name: run_timeseries_nan_time
    setup: [[run, base.yaml, -o, r]]
    after_setup: {r/timeseries.csv: "tick,time_s,searching,collecting,retreating,charging,resting,retired,lost,resources_collected,energy_in,energy_used,energy_left\n0,0.000000,2,0,0,0,0,0,0,0,2,0,2\n5,nan,2,0,0,0,0,0,0,0,2,0.001,1.999\n"}
    run: [plot, r, --format, png]
    message: "battswarm plot: r/timeseries.csv:3: column 'time_s': expected a finite number, got \"nan\""
    absent: [r/figures]
  - name: run_timeseries_backwards
    setup: [[run, base.yaml, -o, r]]
    after_setup: {r/timeseries.csv: "tick,time_s,searching,collecting,retreating,charging,resting,retired,lost,resources_collected,energy_in,energy_used,energy_left\n10,2.000000,2,0,0,0,0,0,0,0,2,0.002,1.998\n5,1.000000,2,0,0,0,0,0,0,0,2,0.001,1.999\n"}
    run: [plot, r, --format, png]
    message: "battswarm plot: r/timeseries.csv:3: column 'tick': 5 is before the previous row's 10 (the column must not go backwards)"
    absent: [r/figures]
  - name: run_timeseries_inf_energy
    setup: [[run, base.yaml, -o, r]]
    after_setup: {r/timeseries.csv: "tick,time_s,searching,collecting,retreating,charging,resting,retired,lost,resources_collected,energy_in,energy_used,energy_left\n0,0.000000,2,0,0,0,0,0,0,0,2,0,2\n5,1.000000,2,0,0,0,0,0,0,0,2,-inf,1.999\n"}
    run: [plot, r, --format, png]
    message: "battswarm plot: r/timeseries.csv:3: column 'energy_used': expected a finite number, got \"-inf\""
    absent: [r/figures]
  - name: run_timeseries_huge_energy_plots  # a huge but finite number is a number
    setup: [[run, base.yaml, -o, r]]
    after_setup: {r/timeseries.csv: "tick,time_s,searching,collecting,retreating,charging,resting,retired,lost,resources_collected,energy_in,energy_used,energy_left\n0,0.000000,2,0,0,0,0,0,0,0,2,0,2\n5,1.000000,2,0,0,0,0,0,0,0,1e308,0.001,1.999\n"}
    run: [plot, r, --figure, energy, --format, png]
    exit: 0
    message: "wrote r/figures/energy.png"
    lines: 3
    absent: []
  - name: run_rounds_negative_round
    setup: [[run, base.yaml, -o, r]]
    after_setup: {r/rounds.csv: "robot,round,t_leave_s,t_return_s,f,v,dE,EL_before,C_before,EL_after,C_after,EU_after,eee,nest_delay_s\n0,-7,0.2,1.4,0,0,0.01,0.3,0.7,0.3,0.7,1,0,0\n"}
    run: [plot, r, --format, png]
    message: "battswarm plot: r/rounds.csv:2: column 'round': expected a non-negative integer, got \"-7\""
  - name: run_rounds_robot_out_of_range
    setup: [[run, base.yaml, -o, r]]
    after_setup: {r/rounds.csv: "robot,round,t_leave_s,t_return_s,f,v,dE,EL_before,C_before,EL_after,C_after,EU_after,eee,nest_delay_s\n99999999999999999999,0,0.2,1.4,0,0,0.01,0.3,0.7,0.3,0.7,1,0,0\n"}
    run: [plot, r, --format, png]
    message: "battswarm plot: r/rounds.csv:2: column 'robot': integer out of range \"99999999999999999999\""
  - name: run_rounds_return_before_leave
    setup: [[run, base.yaml, -o, r]]
    after_setup: {r/rounds.csv: "robot,round,t_leave_s,t_return_s,f,v,dE,EL_before,C_before,EL_after,C_after,EU_after,eee,nest_delay_s\n0,0,1.4,0.2,0,0,0.01,0.3,0.7,0.3,0.7,1,0,0\n"}
    run: [plot, r, --format, png]
    message: "battswarm plot: r/rounds.csv:2: column 't_return_s': 0.2 is before t_leave_s 1.4 (time must not go backwards)"
  - name: run_summary_nan_eta
    setup: [[run, base.yaml, -o, r]]
    after_setup: {r/summary.csv: "method,swarm_size,seed,ticks,sim_seconds,stop_reason,resources_collected,energy_used,energy_left,energy_in,eta,eta_prime,robots_lost,robots_retired,rounds\nbaseline,2,0,10,2,time_limit,0,0.005,1.995,2,nan,0,0,0,0\n"}
    run: [report, r]
    message: "battswarm report: r/summary.csv:2: column 'eta': expected a finite number, got \"nan\""
    absent: [r/report.md]
