# `render`, videos, stills and trajectory.bin: a recording cut short or damaged, a config it does
# not match, an odd frame size blamed on the right key, an unwritable render folder, and batches
# whose runs would write one video or still.
defaults:
  files:
    base.yaml: "swarm: {size: 4}\nstop: {time_limit_s: 10}\n"
  setup: [[run, base.yaml, -o, r, --quiet, output.trajectory=true]]
  unchanged: [r]
cases:
  - name: odd_width_blames_width  # set in the file, with the height given after it
    setup: []
    unchanged: []
    files: {x.yaml: "render: {video: true, width: 321}\n"}
    run: [check, x.yaml, render.height=240]
    message: "x.yaml:1:30: render.width: H.264 video needs an even frame size (got 321x240, expected even width and height)"
  - name: odd_height_blames_height
    setup: []
    unchanged: []
    run: [check, base.yaml, render.height=241, render.width=320, render.video=true]
    regex: "^<override>:1:\\d+: render\\.height: H\\.264 video needs an even frame size \\(got 320x241,"
  - name: render_odd_width
    run: [render, r, width=321, height=240]
    regex: "^battswarm render: <override>:1:\\d+: render\\.width: H\\.264 video needs an even frame size \\(got 321x240,"
  - name: render_cut_at_a_record_boundary  # the end record cut off: the records left look whole
    truncate: {r/trajectory.bin: 36}
    run: [render, r, width=64, height=64]
    regex: "^battswarm render: r/trajectory\\.bin: record 21 at byte \\d+: no end record: the file ends after 21 whole records \\(cut short, or its run did not finish\\); nothing rendered \\(r left as it was\\)\n"
  - name: render_cut_mid_record
    truncate: {r/trajectory.bin: 100}
    run: [render, r, width=64, height=64]
    regex: "^battswarm render: r/trajectory\\.bin: record 20 at byte \\d+: truncated record \\(expected \\d+ bytes, file has \\d+; the file is cut short\\); nothing rendered"
  - name: render_record_claims_260_mb  # 58 bytes: a header, then a record whose size field says 260 MB
    setup: [[run, base.yaml, -o, r, --quiet, output.trajectory=true]]
    generate: {r/trajectory.bin: {hex: "4253575452414a000200000004000000000000000000e03f0800626173656c696e65534e415000497f0f00000000000000000000000000000000"}}
    unchanged: []
    run: [render, r, width=64, height=64]
    message: "battswarm render: r/trajectory.bin: record 0 at byte 34: implausible record size (got 260000000 bytes, expected 40 to 521 for 4 robots and at most 29 resources); nothing rendered (r left as it was)"
  - name: render_absurd_swarm_size  # 4 000 000 000 robots in the header
    generate: {r/trajectory.bin: {hex: "4253575452414a000200000000286bee000000000000e03f0800626173656c696e65"}}
    unchanged: []
    run: [render, r, width=64, height=64]
    message: "battswarm render: r/trajectory.bin: header at byte 12: implausible swarm size (got 4000000000, expected 1 to 100000)"
  - name: render_version_1
    generate: {r/trajectory.bin: {hex: "4253575452414a000100000004000000000000000000e03f0800626173656c696e65"}}
    unchanged: []
    run: [render, r, width=64, height=64]
    message: "r/trajectory.bin: header at byte 8: format version 1, written by an older battswarm without an end record"
  # only render keys may change at render time: a key of the run's config would draw a world the
  # recording does not hold (the reader's own checks of a config against its trajectory are in
  # tests/render/trajectory_test.cpp and tests/app/render_faults_test.cpp)
  - name: render_swarm_size_not_the_runs
    run: [render, r, swarm.size=8, width=64, height=64]
    message: "battswarm render: swarm.size: only render keys may change at render time (the run was recorded with its own config; expected render.KEY or one of from, to,"
  - name: render_method_not_the_runs
    run: [render, r, method=null, width=64, height=64]
    message: "battswarm render: method: only render keys may change at render time"
  - name: render_tick_length_not_the_runs
    run: [render, r, physics.control_hz=10, width=64, height=64]
    message: "battswarm render: physics.control_hz: only render keys may change at render time"
  - name: render_arena_not_the_runs
    run: [render, r, arena.size_x=20, arena.nest_center.x=15, width=64, height=64]
    message: "battswarm render: arena.size_x: only render keys may change at render time"
  - name: render_key_misspelt
    run: [render, r, widht=64]
    message: "; did you mean width?"
  - name: render_unwritable_folder
    dirs: [r/ro]
    mode: {r/ro: "555"}
    as_user: nobody
    run: [render, r, dir=ro, width=64, height=64]
    exit: 1
    message: "battswarm render: r/ro: cannot write into the render folder: Permission denied; nothing rendered (r/ro left as it was)"
  - name: render_folder_is_a_file
    after_setup: {r/afile: "not a folder\n"}
    run: [render, r, dir=afile, width=64, height=64]
    exit: 1
    message: "battswarm render: r/afile: exists and is not a folder (render.dir); nothing rendered (r/afile left as it was)"
  - name: batch_shared_absolute_video
    setup: []
    unchanged: []
    files: {b.yaml: "base: base.yaml\nrun: {render: {video: true, dir: /nonexistent/battswarm-videos}}\nseeds: 2\n"}
    run: [batch, b.yaml, -o, out]
    message: "b.yaml:2:34: render.dir: two runs would write the same file, and only the last would be kept (got /nonexistent/battswarm-videos/video.mp4 from runs seed=0 and seed=1, expected a render folder per run: a relative render.dir inside the run's folder, or none)"
    absent: [out]
  - name: batch_shared_relative_video  # ../together leaves runs/<id>: every run writes runs/together
    setup: []
    unchanged: []
    files: {b.yaml: "base: base.yaml\nrun: {render: {video: true, dir: ../together}}\nsweep: {method: [baseline, null]}\n"}
    run: [check, b.yaml]
    message: "b.yaml:2:34: render.dir: two runs would write the same file, and only the last would be kept (got runs/together/video.mp4 in the batch folder from runs method=baseline,seed=0 and method=null,seed=0,"
  - name: batch_shared_still  # no video, but the same still
    setup: []
    unchanged: []
    files: {b.yaml: "base: base.yaml\nrun: {render: {frames_at_s: [2, 5], dir: /nonexistent/stills}}\nsweep: {render.frames_at_s: [[1, 5], [5]]}\n"}
    run: [check, b.yaml]
    message: "render.dir: two runs would write the same file, and only the last would be kept (got /nonexistent/stills/frame_000005.00.png from runs render.frames_at_s=_1,_5_,seed=0 and render.frames_at_s=_5_,seed=0,"
  - name: batch_video_into_another_runs_folder  # "../render.dir=,seed=0" is the first run's own folder
    setup: []
    unchanged: []
    files: {b.yaml: "base: base.yaml\nrun: {render: {video: true}}\nsweep: {render.dir: [\"\", \"../render.dir=,seed=0\"]}\n"}
    run: [check, b.yaml]
    message: "render.dir: two runs would write the same file"

