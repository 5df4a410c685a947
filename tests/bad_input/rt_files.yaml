# A user's file where battswarm writes is refused, never emptied or removed: a lock file holding
# other text, and files added to an earlier run's folder before `run --force`.
defaults:
  files:
    base.yaml: "swarm: {size: 2}\nstop: {time_limit_s: 2}\noutput: {trajectory: false}\n"
    tiny.yaml: "base: base.yaml\nsweep:\n  method: [null, baseline]\nseeds: 1\n"
cases:
  - name: lock_file_holding_a_users_text
    files:
      out/.battswarm.lock: "my notes\n"
    run: [batch, tiny.yaml, -o, out, -j, "1"]
    message: "battswarm batch: out/.battswarm.lock: a file holding other text, not battswarm's lock file; it is left as it is"
    unchanged: [out]
  - name: force_over_a_hand_made_figure
    setup: [[run, base.yaml, -o, rf, -q]]
    after_setup:
      rf/figures/my_annotated.png: "HAND\n"
    run: [run, base.yaml, -o, rf, -q, --force]
    message: "and this one holds rf/figures/my_annotated.png; remove it yourself or give another folder"
    unchanged: [rf]
  - name: force_over_a_still_the_run_did_not_render
    setup: [[run, base.yaml, -o, rf, -q]]
    after_setup:
      rf/frame_cover.png: "m\n"
    run: [run, base.yaml, -o, rf, -q, --force]
    message: "and this one holds rf/frame_cover.png"
    unchanged: [rf]
