# The YAML reader's own refusals, in every kind of input it reads (run configs, batch files,
# sweep lists, overrides) and through every verb that reads one: explicit tags, bytes YAML
# text may not hold, sections with nothing in them, and lists past their length limit. Each a
# located one-line error, exit 2, nothing written.
defaults:
  files:
    base.yaml: "swarm: {size: 4}\nstop: {time_limit_s: 30}\n"
  run: [check, x.yaml]
  absent: [out]
cases:
  # explicit tags: a tag would decide how a value is read instead of its key's type
  - name: tag_str_as_integer  # `"4"` is refused as a size; so is `!!str 4`
    files: {x.yaml: "swarm: {size: !!str 4}\n"}
    message: "x.yaml:1:15: swarm.size: a YAML tag (got !!str, expected a value without a tag: the key's type says how it is read)"
  - name: tag_custom
    files: {x.yaml: "method: !custom null\n"}
    message: "x.yaml:1:9: method: a YAML tag (got !custom,"
  - name: tag_binary
    files: {x.yaml: "render:\n  dir: !!binary aGk=\n"}
    message: "x.yaml:2:8: render.dir: a YAML tag (got !!binary,"
  - name: tag_non_specific  # `! x` means a string, as "x" does: refused all the same
    files: {x.yaml: "render:\n  dir: ! x\n"}
    message: "x.yaml:2:8: render.dir: a YAML tag (got !,"
  - name: tag_on_a_key
    files: {x.yaml: "swarm:\n  !!str size: 4\n"}
    message: "x.yaml:2:3: swarm: a YAML tag (got !!str,"
  - name: tag_on_a_section
    files: {x.yaml: "arena: !!map {size_x: 12}\n"}
    message: "x.yaml:1:8: arena: a YAML tag (got !!map,"
  - name: tag_with_show
    files: {x.yaml: "seed: !!int 3\n"}
    run: [show, x.yaml]
    message: "x.yaml:1:7: seed: a YAML tag (got !!int,"
  - name: tag_with_run
    files: {x.yaml: "stop: {time_limit_s: !!float 2}\n"}
    run: [run, x.yaml, -o, out]
    message: "x.yaml:1:22: stop.time_limit_s: a YAML tag (got !!float,"
  - name: tag_in_an_override
    run: [check, base.yaml, "swarm.size=!!str 4"]
    message: "<override>:1:12: swarm.size: a YAML tag (got !!str,"
  - name: tag_in_a_base_file
    files:
      b.yaml: "base: base.yaml\nseeds: 1\n"
      base.yaml: "swarm: {size: !!int 4}\n"
    run: [batch, b.yaml, -o, out]
    message: "base.yaml:1:15: swarm.size: a YAML tag (got !!int,"
  - name: tag_in_a_batch_name
    files: {b.yaml: "name: !!str fig\nbase: base.yaml\n"}
    run: [batch, b.yaml, -o, out]
    message: "b.yaml:1:7: name: a YAML tag (got !!str,"
  - name: tag_in_a_sweep_list
    files: {b.yaml: "base: base.yaml\nsweep:\n  swarm.size: [2, !!int 3]\n"}
    run: [batch, b.yaml, -o, out]
    message: "b.yaml:3:19: sweep.swarm.size[1]: a YAML tag (got !!int,"
  - name: tag_in_seeds
    files: {b.yaml: "base: base.yaml\nseeds: !!int 2\n"}
    run: [check, b.yaml]
    message: "b.yaml:2:8: seeds: a YAML tag (got !!int,"
  - name: tag_in_an_inline_run
    files: {b.yaml: "run: {swarm: {size: !custom 2}}\nseeds: 1\n"}
    run: [slurm, b.yaml, --array, "1", -o, out]
    message: "b.yaml:1:21: run.swarm.size: a YAML tag (got !custom,"
  - name: tag_in_videos
    files: {b.yaml: "base: base.yaml\nseeds: 2\nvideos:\n  - {seed: !!int 0}\n"}
    run: [show, b.yaml]
    message: "b.yaml:4:12: videos[0].seed: a YAML tag (got !!int,"

  # bytes YAML text may not hold, found before yaml-cpp misreads them
  - name: one_nul_byte  # yaml-cpp called it an "unknown escape character"
    generate: {x.yaml: {hex: "00"}}
    message: "x.yaml:1:1: a control character in the text (got \\x00, expected printable UTF-8; write it as an escape in a double-quoted string)"
  - name: nul_in_a_batch
    generate: {b.yaml: {prefix: "base: base.yaml\nseeds: 1", hex: "000a"}}
    run: [batch, b.yaml, -o, out]
    message: "b.yaml:2:9: a control character in the text (got \\x00,"
  - name: not_utf8
    generate: {x.yaml: {prefix: "seed: 1\nmethod: \"", hex: "ff22", suffix: "\n"}}
    message: "x.yaml:2:10: not UTF-8 text (got byte \\xff, expected a config in UTF-8)"
  - name: not_utf8_latin1_comment  # a config saved as Latin-1
    generate: {x.yaml: {prefix: "# caf", hex: "e9", suffix: "\nseed: 1\n"}}
    run: [show, x.yaml]
    message: "x.yaml:1:6: not UTF-8 text (got byte \\xe9,"
  - name: utf16  # yaml-cpp would read UTF-16; these messages count UTF-8 bytes
    generate: {x.yaml: {hex: "fffe730065006500640003a000"}}
    message: "x.yaml:1:1: not UTF-8 text (got byte \\xff,"
  - name: escape_byte
    generate: {x.yaml: {prefix: "method: null", hex: "1b5b326a", suffix: "\n"}}
    message: "x.yaml:1:13: a control character in the text (got \\x1b,"
  - name: lone_carriage_return
    generate: {x.yaml: {prefix: "seed: 1", hex: "0d", suffix: "method: null\n"}}
    message: "x.yaml:1:8: a carriage return without a newline (got \\r, expected \\n or \\r\\n line ends)"
  - name: unicode_line_separator
    generate: {x.yaml: {prefix: "seed: 1", hex: "e280a8", suffix: "method: null\n"}}
    message: "x.yaml:1:8: a Unicode line break (got \\u2028,"
  - name: escape_that_gives_a_lone_byte  # yaml-cpp reads "\_" (U+00A0) as the byte A0
    files: {x.yaml: "render: {dir: \"caf\\_\"}\n"}
    message: "x.yaml:1:15: render.dir: not UTF-8 text (got \"caf\\xa0\", expected UTF-8; write the character itself, not \\_ or \\N)"
  - name: control_in_an_override
    run: [check, base.yaml, "method=nu\x01ll"]
    message: "<override>:1:10: method: a control character in the text (got \\x01,"

  # a section with nothing in it (or a scalar where a mapping goes) sets nothing: a slip
  - name: section_without_value
    files: {x.yaml: "swarm:\nstop: {time_limit_s: 30}\n"}
    message: "x.yaml:1:1: swarm: expected a mapping (got an empty value)"
  - name: section_null
    files: {x.yaml: "stop: null\n"}
    message: "x.yaml:1:7: stop: expected a mapping (got null)"
  - name: section_empty_mapping
    files: {x.yaml: "robot: {}\n"}
    message: "x.yaml:1:8: robot: expected a mapping of keys (got an empty mapping)"
  - name: section_scalar
    files: {x.yaml: "physics: fast\n"}
    message: "x.yaml:1:10: physics: expected a mapping (got \"fast\")"
  - name: nested_x_y_without_value
    files: {x.yaml: "arena:\n  nest_center:\n  size_x: 12\n"}
    message: "x.yaml:2:3: arena.nest_center: expected a mapping {x: .., y: ..} (got an empty value)"
  - name: section_override_without_value
    run: [check, base.yaml, "swarm="]
    message: "<override>:1:7: swarm: expected a mapping (got an empty value)"
  - name: section_in_a_batch_run
    files: {b.yaml: "run:\n  swarm:\nseeds: 1\n"}
    run: [batch, b.yaml, -o, out]
    message: "b.yaml:2:3: swarm: expected a mapping (got an empty value)"
  - name: empty_config_mapping  # as an empty file is refused
    files: {x.yaml: "{}\n"}
    message: "x.yaml:1:1: expected a mapping of config keys (got an empty mapping)"
  - name: empty_inline_run
    files: {b.yaml: "base: base.yaml\nrun: {}\n"}
    run: [batch, b.yaml, -o, out]
    message: "b.yaml:2:6: expected a mapping of config keys (got an empty mapping)"
  - name: section_in_a_sweep_list
    files: {b.yaml: "base: base.yaml\nsweep:\n  adaptive: [{EL_init: 0.2}, {}]\n"}
    run: [check, b.yaml]
    message: "b.yaml:3:30: adaptive: expected a mapping of keys (got an empty mapping)"

  # list-valued keys are bounded at load, before their items are read
  - name: too_many_stills
    generate: {x.yaml: {prefix: "stop: {time_limit_s: 30}\nrender:\n  frames_at_s: [", text: "1, ", repeat: 10000, suffix: "1]\n"}}
    message: "x.yaml:3:16: render.frames_at_s: too many items (got 10001, expected at most 10000)"
  - name: too_many_stills_in_an_override
    run: [check, base.yaml, "render.frames_at_s=[@REPEAT:1,:10001@1]"]
    message: "<override>:1:20: render.frames_at_s: too many items (got 10002, expected at most 10000)"
