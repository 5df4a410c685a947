# Declared analyses: a batch file's analysis: section (battswarm check / batch) and a file given
# to `battswarm report DIR --analysis FILE`, each refused with its place, exit 2, no report written.
defaults:
  files:
    base.yaml: "swarm: {size: 2}\nstop: {time_limit_s: 2}\n"
    # a batch folder as `battswarm batch` wrote it (method swept: baseline, null; seeds: 2)
    done/runs.csv: |
      run_id,status,method,swarm_size,seed,ticks,sim_seconds,stop_reason,resources_collected,energy_used,energy_left,energy_in,eta,eta_prime,robots_lost,robots_retired,rounds
      "method=baseline,seed=0",ok,baseline,2,0,10,2.000000,time_limit,1,0.0050000000000000001,1.9950000000000001,2,0.5,0.5,0,0,0
      "method=baseline,seed=1",ok,baseline,2,1,10,2.000000,time_limit,2,0.0050000000000000001,1.9950000000000001,2,1,1,0,0,0
      "method=null,seed=0",ok,null,2,0,10,2.000000,time_limit,2,0.0050000000000000001,1.9950000000000001,2,1,1,0,0,0
      "method=null,seed=1",ok,null,2,1,10,2.000000,time_limit,3,0.0050000000000000001,1.9950000000000001,2,1.5,1.5,0,0,0
    done/manifest.csv: "run_id,method,seed\n\"method=baseline,seed=0\",baseline,0\n\"method=baseline,seed=1\",baseline,1\n\"method=null,seed=0\",null,0\n\"method=null,seed=1\",null,1\n"
  absent: [done/report.md]
cases:
  - name: good_analysis_file  # the folder and a good declaration: the report is written
    files: {a.yaml: "comparisons:\n  - name: x\n    treatment: {method: null}\n    reference: {method: baseline}\n"}
    run: [report, done, --analysis, a.yaml]
    exit: 0
    message: "wrote done/report.md"
    absent: []
  - name: batch_unknown_holds
    files: {x.yaml: "base: base.yaml\nsweep: {method: [baseline, null]}\nanalysis:\n  comparisons:\n    - name: x\n      treatment: {method: null}\n      reference: {method: baseline}\n      holds: every\n"}
    run: [check, x.yaml]
    message: "x.yaml:8:14: analysis.comparisons[0].holds: expected all, most or any (got \"every\")"
  - name: batch_analysis_not_a_mapping
    files: {x.yaml: "base: base.yaml\nsweep: {method: [baseline, null]}\nanalysis: [paper_claims]\n"}
    run: [check, x.yaml]
    message: "x.yaml:3:11: analysis: expected a mapping of include, comparisons, equivalence, factor_effects (got a list)"
  - name: batch_value_not_swept
    files: {x.yaml: "base: base.yaml\nsweep: {method: [baseline, null]}\nanalysis:\n  comparisons:\n    - name: x\n      treatment: {method: nul}\n      reference: {method: baseline}\n"}
    run: [batch, x.yaml, -o, out]
    message: "x.yaml:6:27: x.treatment.method: no run of this batch has this value (got \"nul\", expected one of baseline, null)"
    absent: [out]
  - name: batch_unknown_include
    files: {x.yaml: "base: base.yaml\nanalysis: {include: [paper_claim]}\n"}
    run: [check, x.yaml]
    message: "x.yaml:2:22: analysis.include[0]: unknown shipped analysis (got \"paper_claim\", expected one of paper_claims)"
  - name: report_analysis_missing_file
    run: [report, done, --analysis, nope.yaml]
    message: "battswarm report: nope.yaml: no such file (expected an analysis file)"
  - name: report_analysis_malformed
    files: {a.yaml: "comparisons: [\n"}
    run: [report, done, --analysis, a.yaml]
    regex: "^battswarm report: a\\.yaml:2:1: malformed YAML \\("
  - name: report_analysis_unknown_key
    files: {a.yaml: "comparisons:\n  - name: x\n    treatment: {method: null}\n    reference: {method: baseline}\n    margin: 0.05\n"}
    run: [report, done, --analysis, a.yaml]
    message: "battswarm report: a.yaml:5:5: comparisons[0].margin: unknown key (expected one of name"
  - name: report_analysis_unknown_measure
    files: {a.yaml: "factor_effects:\n  - name: x\n    treatment: {method: null}\n    reference: {method: baseline}\n    factor: swarm.size\n    measure: efficiency\n"}
    run: [report, done, --analysis, a.yaml]
    message: "battswarm report: a.yaml:6:14: factor_effects[0].measure: unknown measure (got \"efficiency\", expected one of eta_prime"
  - name: report_analysis_no_value
    run: [report, done, --analysis]
    message: "battswarm report: --analysis needs a file name (see battswarm report --help)"
  - name: report_analysis_for_a_study
    files: {a.yaml: "include: [paper_claims]\n"}
    setup: [[report, done]]
    run: [report, done, done2, --analysis, a.yaml]
    dirs: [done2]
    message: "battswarm report: --analysis applies to one batch folder"
    absent: []
