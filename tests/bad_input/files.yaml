# Files that cannot be configs: missing, unreadable, a folder, a device, too large. A config
# or batch file over 1 MiB is refused before parsing, with its size in the message.
defaults:
  files:
    base.yaml: "swarm: {size: 4}\nstop: {time_limit_s: 30}\n"
  absent: [out]
cases:
  - name: missing_file
    run: [check, nope.yaml]
    message: "nope.yaml:1:1: cannot open the file (No such file or directory)"
  - name: folder_as_config
    run: [check, .]
    message: ".:1:1: cannot open the file (it is a folder)"
  - name: unreadable
    mode: {base.yaml: "000"}
    as_user: nobody
    run: [check, base.yaml]
    message: "base.yaml:1:1: cannot open the file (Permission denied)"
  - name: unreadable_batch
    files: {b.yaml: "base: base.yaml\n"}
    mode: {b.yaml: "000"}
    as_user: nobody
    run: [check, b.yaml]
    message: "b.yaml:1:1: cannot open the file (Permission denied)"
  - name: unreadable_base
    files: {b.yaml: "base: base.yaml\n"}
    mode: {base.yaml: "000"}
    as_user: nobody
    run: [check, b.yaml]
    message: "base.yaml:1:1: cannot open the file (Permission denied)"
  # the issue's 22 MB file took 14 s and 1.26 GB; this one is a valid config padded with
  # comments, so only its size can refuse it
  - name: large_config
    generate: {big.yaml: {prefix: "swarm: {size: 4}\n", text: "# padding padding padding\n", repeat: 850000}}
    run: [check, big.yaml]
    message: "big.yaml:1:1: file too large (got 22100017 bytes = 21.1 MiB, expected at most 1048576 bytes = 1 MiB"
  - name: just_over_the_limit
    generate: {big.yaml: {text: "#", repeat: 1048577}}
    run: [check, big.yaml]
    message: "big.yaml:1:1: file too large (got 1048577 bytes = 1.0 MiB"
  - name: large_run_config
    generate: {big.yaml: {prefix: "swarm: {size: 4}\n", text: "#\n", repeat: 600000}}
    run: [run, big.yaml, -o, out]
    message: "big.yaml:1:1: file too large (got 1200017 bytes"
  - name: large_batch
    generate: {b.yaml: {prefix: "base: base.yaml\n", text: "#\n", repeat: 600000}}
    run: [batch, b.yaml, -o, out]
    message: "b.yaml:1:1: file too large (got 1200016 bytes"
  - name: large_base
    files: {b.yaml: "base: big.yaml\n"}
    generate: {big.yaml: {prefix: "swarm: {size: 4}\n", text: "#\n", repeat: 600000}}
    run: [batch, b.yaml, -o, out]
    message: "big.yaml:1:1: file too large (got 1200017 bytes"
  - name: device_without_end  # no size to check: read one byte past the limit
    run: [check, /dev/zero]
    message: "/dev/zero:1:1: file too large (got more than 1048576 bytes"
  - name: missing_base
    files: {b.yaml: "base: paper.yml\n"}
    run: [check, b.yaml]
    message: "b.yaml:1:7: base: no such run config file (got \"paper.yml\""
  - name: base_is_folder
    files: {b.yaml: "base: sub\n"}
    dirs: [sub]
    run: [check, b.yaml]
    message: "b.yaml:1:7: base: no such run config file (got \"sub\""
  - name: missing_batch
    run: [batch, nope.yaml, -o, out]
    message: "nope.yaml:1:1: cannot open the file (No such file or directory)"
  - name: render_override_numbered_as_given  # the first key=value after RUN_DIR is <override>:1
    setup: [[run, base.yaml, -o, r, --quiet, stop.time_limit_s=2, output.trajectory=true]]
    run: [render, r, render.width=320, camera=sideways]
    message: "render.camera: unknown name (got \"sideways\""
    regex: "^battswarm render: <override>:2:\\d+: render\\.camera: "
    unchanged: [r]
  - name: run_empty_out  # not the default folder: an empty -o is a mistake
    run: [run, base.yaml, -o, ""]
    message: "battswarm run: -o needs a folder"
  - name: batch_empty_out
    files: {tiny.yaml: "base: base.yaml\nseeds: 1\n"}
    run: [batch, tiny.yaml, -o, ""]
    message: "battswarm batch: -o: expected a value after it (got an empty one)"
  - name: render_nothing_to_render
    setup: [[run, base.yaml, -o, r, --quiet, stop.time_limit_s=2, output.trajectory=true]]
    run: [render, r, render.video=false]
    message: "battswarm render: nothing to render (render.video=false and no render.frames_at_s)"
    unchanged: [r]
  - name: render_missing_folder
    run: [render, nowhere]
    exit: 2
    regex: "nowhere"
