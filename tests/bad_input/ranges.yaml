# Values out of range and contradictory values, in files and overrides. Every number has a
# finite range a run can reach; a contradiction names the key set last and where it was set
# (an override as <override>:N:COL).
defaults:
  files:
    base.yaml: "swarm: {size: 4}\nstop: {time_limit_s: 30}\n"
  run: [check, x.yaml]
  absent: [out]
cases:
  - name: negative_size
    files: {x.yaml: "swarm: {size: -4}\n"}
    message: "x.yaml:1:15: swarm.size: out of range (got -4, expected a value in [1, 100000])"
  - name: int_overflow
    files: {x.yaml: "swarm: {size: 99999999999}\n"}
    message: "x.yaml:1:15: swarm.size: out of range (got 99999999999"
  - name: unit_range
    files: {x.yaml: "energy:\n  alpha_s: 1.5\n"}
    message: "x.yaml:2:12: energy.alpha_s: out of range (got 1.5, expected a value in [0, 1])"
  - name: time_limit_1e300
    run: [check, base.yaml, stop.time_limit_s=1e300]
    message: "<override>:1:19: stop.time_limit_s: out of range (got 1e300, expected a value in [0.001, 1000000])"
  - name: arena_1e300
    files: {x.yaml: "arena: {size_x: 1e300}\n"}
    message: "x.yaml:1:17: arena.size_x: out of range (got 1e300, expected a value in [0.1, 1000])"
  - name: nest_delay_1e300  # once rounded to ticks, it overflowed int64
    files: {x.yaml: "energy: {nest_delay_s: 1e300}\n"}
    message: "x.yaml:1:24: energy.nest_delay_s: out of range (got 1e300, expected a value in [0, 1000000])"
  - name: stride_too_fine  # time / stride overflowed int64
    files: {x.yaml: "render: {stride_s: 1e-12}\n"}
    message: "x.yaml:1:20: render.stride_s: out of range (got 1e-12, expected a value in [0.001, 1000000])"
  - name: mass_huge
    files: {x.yaml: "robot: {mass: 1e30}\n"}
    message: "x.yaml:1:15: robot.mass: out of range (got 1e30, expected a value in [0.01, 1000])"
  - name: vec2_component
    files: {x.yaml: "arena: {nest_center: {x: -5, y: 3}}\n"}
    message: "x.yaml:1:26: arena.nest_center.x: out of range (got -5, expected a value in [0, 1000])"
  - name: vec2_override
    run: [check, base.yaml, arena.nest_size.x=0]
    message: "<override>:1:19: arena.nest_size.x: out of range (got 0, expected a value in [0.01, 1000])"
  - name: not_finite
    files: {x.yaml: "robot: {speed: 1e999}\n"}
    message: "x.yaml:1:16: robot.speed: expected a finite number (got 1e999)"
  - name: nan
    files: {x.yaml: "robot: {speed: nan}\n"}
    message: "x.yaml:1:16: robot.speed: expected a finite number (got \"nan\")"
  - name: underflow
    files: {x.yaml: "robot: {heading_noise: 1e-400}\n"}
    message: "x.yaml:1:24: robot.heading_noise: out of range (got 1e-400"
  - name: seed_negative
    files: {x.yaml: "seed: -1\n"}
    message: "x.yaml:1:7: seed: expected a non-negative integer (got -1)"
  - name: seed_too_large
    files: {x.yaml: "seed: 18446744073709551616\n"}
    message: "x.yaml:1:7: seed: out of range (got 18446744073709551616, expected at most 2^64-1)"
  - name: too_many_stills
    generate: {x.yaml: {prefix: "render: {frames_at_s: [0", text: ", 0", repeat: 10000, suffix: "]}\n"}}
    message: "x.yaml:1:23: render.frames_at_s: too many items (got 10001, expected at most 10000)"
  # contradictions
  - name: el_plus_c
    files: {x.yaml: "adaptive: {EL_init: 0.7, C_init: 0.4}\n"}
    message: "x.yaml:1:34: adaptive.C_init: EL_init + C_init exceeds a full battery (got 0.7 + 0.4"
  - name: nest_outside
    files: {x.yaml: "arena: {nest_center: {x: 11.8, y: 3}}\n"}
    message: "x.yaml:1:22: arena.nest_center: the nest is not inside the arena"
  - name: too_many_robots
    files: {x.yaml: "swarm: {size: 3000}\n"}
    message: "x.yaml:1:15: swarm.size: more robots than fit in the arena"
  - name: scatter_box_too_small_blames_the_override  # the override shrank the box, not the base's size
    files: {x.yaml: "swarm: {size: 4}\n"}
    run: [check, x.yaml, swarm.placement=scatter, "swarm.scatter_max={x: 1.1, y: 1.1}"]
    message: "<override>:2:19: swarm.scatter_max: more robots than fit in the scatter box (got 4, expected at most 0"
  - name: arena_too_large_for_robots  # placement would lay out 10^8 spots
    files: {x.yaml: "arena: {size_x: 1000, size_y: 1000}\n"}
    message: "x.yaml:1:31: arena.size_y: arena too large for the robot size (got 1000 x 1000 m = 74316290 squares of one robot diameter 0.116 m, expected at most 10000000)"
  - name: arena_too_large_small_robots
    run: [check, base.yaml, robot.radius=0.01, arena.size_x=100, arena.size_y=100]
    message: "<override>:3:14: arena.size_y: arena too large for the robot size"
  - name: no_tick
    files: {x.yaml: "stop: {time_limit_s: 0.1}\n"}
    message: "x.yaml:1:22: stop.time_limit_s: the run would have no tick"
  # the issue's case: the override that moved the nest is named, not base.yaml:1:1
  - name: override_nest_center_x
    run: [check, base.yaml, arena.nest_center.x=100]
    message: "<override>:1:21: arena.nest_center.x: the nest is not inside the arena (got nest x in [99.5, 100.5]"
  - name: override_nest_center_whole
    run: [check, base.yaml, "arena.nest_center={x: 11.8, y: 3}"]
    message: "<override>:1:19: arena.nest_center: the nest is not inside the arena"
  - name: override_section_moves_nest
    run: [check, base.yaml, "arena={nest_center: {x: 11.8, y: 3}}"]
    message: "<override>:1:21: arena.nest_center: the nest is not inside the arena"
  - name: override_shrinks_arena
    run: [check, base.yaml, method=null, arena.size_y=3]
    message: "<override>:2:14: arena.size_y: the nest is not inside the arena"
  - name: file_key_then_override
    files: {x.yaml: "adaptive:\n  EL_init: 0.6\n"}
    run: [check, x.yaml, adaptive.C_init=0.5]
    message: "<override>:1:17: adaptive.C_init: EL_init + C_init exceeds a full battery"
  - name: override_unknown
    run: [show, base.yaml, swarm.sise=64]
    message: "<override>:1:1: swarm.sise: unknown key"
  - name: override_bad_value
    run: [show, base.yaml, method=null, seed=-3]
    message: "<override>:2:6: seed: expected a non-negative integer (got -3)"
  - name: override_no_equals
    run: [run, base.yaml, -o, out, swarm.size]
    message: "unexpected argument 'swarm.size'"
  - name: override_empty_value
    run: [check, base.yaml, swarm.size=]
    message: "<override>:1:12: swarm.size: expected an integer (got an empty value)"
  - name: override_out_of_range
    run: [run, base.yaml, -o, out, energy.p=2]
    message: "<override>:1:10: energy.p: out of range (got 2"
  - name: override_contradiction
    run: [run, base.yaml, -o, out, labella.P_min=0.04]
    message: "<override>:1:15: labella.P_min: P_init outside [P_min, P_max]"
  - name: override_frames
    run: [check, base.yaml, "render.frames_at_s=[10,40]"]
    message: "<override>:1:20: render.frames_at_s: a still after the end"
  - name: override_newline_in_value
    run: [check, base.yaml, "method=a\nb"]
    message: "<override>:1:8: method: unknown name (got \"a b\""
