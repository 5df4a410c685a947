# Outputs that would replace a user's file are refused in one line (exit 2), nothing written:
# render's stills (as its video), plot's default DIR/figures, view's -o FILE.
defaults:
  files:
    base.yaml: "swarm: {size: 2}\nstop: {time_limit_s: 6}\noutput: {trajectory: true}\n"
  setup: [[run, base.yaml, -o, r, --quiet]]
cases:
  - name: render_still_in_render_dir
    after_setup: {r/udir/frame_000005.00.png: "MINE\n"}
    run: [render, r, render.dir=udir, "frames_at_s=[5]", width=64, height=64]
    message: "battswarm render: r/udir/frame_000005.00.png: exists; a render does not replace a still (give another -o or render.dir, or --force)"
    unchanged: [r/udir]
    absent: [r/udir/render_overview.mp4]
  - name: render_comparison_still_beside_o
    setup: [[run, base.yaml, -o, r, --quiet], [run, base.yaml, -o, r2, --quiet, seed=2]]
    after_setup: {talk/cmp_frame_000005.00.png: "SLIDE\n", talk/frame_1.tmp-99997.png: "m\n", talk/render_x.tmp-99997.mp4: "m\n"}
    run: [render, r, r2, -o, talk/cmp.mp4, "render.frames_at_s=[5]", render.width=160, render.height=90]
    message: "battswarm render: talk/cmp_frame_000005.00.png: exists; a render does not replace a still"
    unchanged: [talk]
    absent: [talk/cmp.mp4]
  - name: render_still_of_the_run_itself
    setup: [[run, base.yaml, -o, r, --quiet, "render.frames_at_s=[5]", render.width=64, render.height=64]]
    run: [render, r, video=false, "frames_at_s=[5]", width=32, height=32]
    message: "battswarm render: r/frame_000005.00.png: exists; a render does not replace a still"
    unchanged: [r/frame_000005.00.png]
  - name: plot_default_figures_with_a_users_file
    files:
      sweep.yaml: "base: base.yaml\nseeds: 2\nsweep:\n  method: [baseline, null]\n"
    setup: [[batch, sweep.yaml, -o, done, -j, "1"]]
    after_setup: {done/figures/eta.png: "MINE\n", done/figures/talk/notes.md: "MINE\n"}
    run: [plot, done]
    message: "battswarm plot: done/figures: holds done/figures/eta.png, which plot does not write; DIR/figures holds only the figures an earlier plot listed"
    unchanged: [done/figures]
  - name: plot_x_default_figures_with_a_users_file
    files:
      sweep.yaml: "base: base.yaml\nseeds: 2\nsweep:\n  method: [baseline, null]\n"
    setup: [[batch, sweep.yaml, -o, done, -j, "1"]]
    after_setup: {done/figures/notes.txt: "MINE\n"}
    run: [plot, done, --x, method, --y, eta]
    message: "battswarm plot: done/figures: holds done/figures/notes.txt, which plot does not write"
    unchanged: [done/figures]
  - name: view_o_a_users_file
    after_setup: {notes.html: "MINE\n"}
    run: [view, r, -o, notes.html]
    message: "battswarm view: notes.html: exists; view does not replace it (give -o another file, or --force); nothing written"
    unchanged: [notes.html]
  - name: view_default_name_a_users_file
    after_setup: {r/view.html: "MINE\n"}
    run: [view, r]
    message: "battswarm view: r/view.html: exists; view does not replace it"
    unchanged: [r/view.html]
