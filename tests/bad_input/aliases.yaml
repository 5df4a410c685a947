# YAML aliases that expand exponentially ("billion laughs": 9 levels of 10 = 10^9 leaves in a
# few hundred bytes), at the top level and inside every key that takes a list. yaml-cpp
# shares an alias's nodes, and the loaders never walk a value deeper than its key's type
# allows, so each gets a located error at once, in the time and memory a good config takes
# (measured in docs/config.md).
defaults:
  files:
    base.yaml: "swarm: {size: 4}\nstop: {time_limit_s: 30}\n"
    laughs.yaml: |
      a: &a [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
      b: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a]
      c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b]
      d: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c]
      e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d]
      f: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e, *e]
      g: &g [*f, *f, *f, *f, *f, *f, *f, *f, *f, *f]
      h: &h [*g, *g, *g, *g, *g, *g, *g, *g, *g, *g]
      i: &i [*h, *h, *h, *h, *h, *h, *h, *h, *h, *h]
  absent: [out]
cases:
  - name: top_level
    run: [check, laughs.yaml]
    message: "laughs.yaml:1:1: a: unknown key"
  - name: in_a_list_of_numbers
    files:
      x.yaml: |
        render:
          frames_at_s: [&a [1, 1, 1, 1, 1, 1, 1, 1, 1, 1], &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a], &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b], &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c], &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d], &f [*e, *e, *e, *e, *e, *e, *e, *e, *e, *e], &g [*f, *f, *f, *f, *f, *f, *f, *f, *f, *f], &h [*g, *g, *g, *g, *g, *g, *g, *g, *g, *g], &i [*h, *h, *h, *h, *h, *h, *h, *h, *h, *h]]
    run: [check, x.yaml]
    message: "x.yaml:2:17: render.frames_at_s[0]: expected a number (got a list)"
  - name: as_a_section
    files:
      x.yaml: |
        arena: [&a [1, 1, 1, 1, 1, 1, 1, 1, 1, 1], &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a], &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b], &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c], &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d], &f [*e, *e, *e, *e, *e, *e, *e, *e, *e, *e], &g [*f, *f, *f, *f, *f, *f, *f, *f, *f, *f], &h [*g, *g, *g, *g, *g, *g, *g, *g, *g, *g], &i [*h, *h, *h, *h, *h, *h, *h, *h, *h, *h]]
    run: [check, x.yaml]
    message: "x.yaml:1:8: arena: expected a mapping (got a list)"
  - name: as_a_bool
    files:
      x.yaml: |
        output: {timeseries: [&a [1, 1, 1, 1, 1, 1, 1, 1, 1, 1], &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a], &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b], &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c], &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d], &f [*e, *e, *e, *e, *e, *e, *e, *e, *e, *e], &g [*f, *f, *f, *f, *f, *f, *f, *f, *f, *f], &h [*g, *g, *g, *g, *g, *g, *g, *g, *g, *g], &i [*h, *h, *h, *h, *h, *h, *h, *h, *h, *h]]}
    run: [check, x.yaml]
    message: "x.yaml:1:22: output.timeseries: expected true or false (got a list)"
  - name: self_reference
    files: {x.yaml: "arena: &a {nest_center: *a}\n"}
    run: [check, x.yaml]
    message: "x.yaml:1:12: arena.nest_center.nest_center: unknown key (expected one of x, y)"
  - name: self_referencing_list
    files: {x.yaml: "render: {frames_at_s: &a [1, *a]}\n"}
    run: [check, x.yaml]
    regex: "^x\\.yaml:1:\\d+: render\\.frames_at_s\\[1\\]: expected a number \\(got a list\\)"
  - name: in_an_override
    run: [check, base.yaml, "render.frames_at_s=[&a [1, 1, 1, 1, 1, 1, 1, 1, 1, 1], &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a], &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b], &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c], &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d], &f [*e, *e, *e, *e, *e, *e, *e, *e, *e, *e], &g [*f, *f, *f, *f, *f, *f, *f, *f, *f, *f], &h [*g, *g, *g, *g, *g, *g, *g, *g, *g, *g], &i [*h, *h, *h, *h, *h, *h, *h, *h, *h, *h]]"]
    message: "<override>:1:21: render.frames_at_s[0]: expected a number (got a list)"
  - name: batch_sweep_values
    files:
      b.yaml: |
        base: base.yaml
        sweep:
          robot.speed: [&a [1, 1, 1, 1, 1, 1, 1, 1, 1, 1], &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a], &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b], &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c], &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d], &f [*e, *e, *e, *e, *e, *e, *e, *e, *e, *e], &g [*f, *f, *f, *f, *f, *f, *f, *f, *f, *f], &h [*g, *g, *g, *g, *g, *g, *g, *g, *g, *g], &i [*h, *h, *h, *h, *h, *h, *h, *h, *h, *h]]
    run: [batch, b.yaml, -o, out]
    message: "b.yaml:3:17: robot.speed: expected a number (got a list)"
  - name: batch_zip
    files:
      b.yaml: |
        base: base.yaml
        sweep:
          zip: [&a [1, 1, 1, 1, 1, 1, 1, 1, 1, 1], &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a], &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b], &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c], &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d], &f [*e, *e, *e, *e, *e, *e, *e, *e, *e, *e], &g [*f, *f, *f, *f, *f, *f, *f, *f, *f, *f], &h [*g, *g, *g, *g, *g, *g, *g, *g, *g, *g], &i [*h, *h, *h, *h, *h, *h, *h, *h, *h, *h]]
    run: [batch, b.yaml, -o, out]
    message: "b.yaml:3:9: sweep.zip: expected a mapping of key paths to equal-length lists (got a list)"
  - name: batch_seeds
    files:
      b.yaml: |
        base: base.yaml
        seeds: [&a [1, 1, 1, 1, 1, 1, 1, 1, 1, 1], &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a], &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b], &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c], &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d], &f [*e, *e, *e, *e, *e, *e, *e, *e, *e, *e], &g [*f, *f, *f, *f, *f, *f, *f, *f, *f, *f], &h [*g, *g, *g, *g, *g, *g, *g, *g, *g, *g], &i [*h, *h, *h, *h, *h, *h, *h, *h, *h, *h]]
    run: [batch, b.yaml, -o, out]
    message: "b.yaml:2:9: seeds[0]: expected a count or a list of non-negative integers (got a list"
  - name: batch_videos
    files:
      b.yaml: |
        base: base.yaml
        sweep: {method: [baseline, "null"]}
        videos: [{method: [&a [null, null, null, null, null, null, null, null, null, null], &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a], &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b], &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c], &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d], &f [*e, *e, *e, *e, *e, *e, *e, *e, *e, *e], &g [*f, *f, *f, *f, *f, *f, *f, *f, *f, *f], &h [*g, *g, *g, *g, *g, *g, *g, *g, *g, *g], &i [*h, *h, *h, *h, *h, *h, *h, *h, *h, *h]]}]
    run: [batch, b.yaml, -o, out]
    message: "b.yaml:3:19: method: expected a string (got a list)"
  - name: batch_run_section
    files:
      b.yaml: |
        base: base.yaml
        run: {arena: [&a [1, 1, 1, 1, 1, 1, 1, 1, 1, 1], &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a], &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b], &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c], &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d], &f [*e, *e, *e, *e, *e, *e, *e, *e, *e, *e], &g [*f, *f, *f, *f, *f, *f, *f, *f, *f, *f], &h [*g, *g, *g, *g, *g, *g, *g, *g, *g, *g], &i [*h, *h, *h, *h, *h, *h, *h, *h, *h, *h]]}
    run: [batch, b.yaml, -o, out]
    message: "b.yaml:2:14: arena: expected a mapping (got a list)"
