# Malformed YAML, wrong types and unknown keys in a run config, given to `battswarm check`
# (or `show`/`run`): a located one-line error, exit 2, nothing run.
defaults:
  files:
    base.yaml: "swarm: {size: 4}\nstop: {time_limit_s: 30}\n"
  run: [check, x.yaml]
  absent: [out]
cases:
  - name: syntax
    files: {x.yaml: "swarm: {size: 4\n"}
    message: "x.yaml:2:1: YAML syntax error"
  - name: tab_indent
    files: {x.yaml: "swarm:\n\tsize: 4\n"}
    message: "x.yaml:2:6: YAML syntax error"
  - name: unclosed_quote  # yaml-cpp ends the quoted text at the end of the file
    files: {x.yaml: "method: \"null\n"}
    message: "x.yaml:1:9: method: unknown name (got \"null \""
  - name: undefined_alias
    files: {x.yaml: "swarm: *nowhere\n"}
    regex: "^x\\.yaml:1:\\d+: YAML syntax error"
  - name: second_document  # a second config after --- would be ignored
    files: {x.yaml: "swarm: {size: 4}\n---\nswarm: {size: 8}\n"}
    message: "x.yaml:2:1: a second YAML document (expected one config per file)"
  - name: text_after_document_end
    files: {x.yaml: "swarm: {size: 4}\n...\ngarbage: [\n"}
    message: "x.yaml:3:1: text after the end of the YAML document (...; expected one config per file)"
  - name: control_character_in_string  # a NUL would cut the folder's name short
    files: {x.yaml: "render: {dir: \"a\\x00b\"}\n"}
    message: "x.yaml:1:15: render.dir: expected a folder name without control characters (got \"a\\x00b\")"
  - name: unknown_top
    files: {x.yaml: "swarms: {}\n"}
    message: "x.yaml:1:1: swarms: unknown key"
  - name: unknown_nested
    files: {x.yaml: "robot:\n  sped: 1\n"}
    message: "x.yaml:2:3: robot.sped: unknown key"
  - name: unknown_in_vec2
    files: {x.yaml: "arena:\n  nest_center: {x: 1, z: 2}\n"}
    message: "x.yaml:2:23: arena.nest_center.z: unknown key (expected one of x, y)"
  - name: duplicate_key
    files: {x.yaml: "seed: 1\nseed: 2\n"}
    message: "x.yaml:2:1: seed: duplicate key"
  - name: key_not_scalar
    files: {x.yaml: "? [a, b]\n: 1\n"}
    regex: "^x\\.yaml:1:\\d+: expected a key name \\(got a list\\)"
  - name: wrong_type
    files: {x.yaml: "swarm:\n  size: abc\n"}
    message: "x.yaml:2:9: swarm.size: expected an integer (got \"abc\")"
  - name: float_for_int
    files: {x.yaml: "physics: {substeps: 2.5}\n"}
    message: "x.yaml:1:21: physics.substeps: expected an integer (got 2.5)"
  - name: quoted_number
    files: {x.yaml: "swarm: {size: \"16\"}\n"}
    message: "x.yaml:1:15: swarm.size: expected an integer (got \"16\")"
  - name: list_for_scalar
    files: {x.yaml: "method: [null]\n"}
    message: "x.yaml:1:9: method: expected a string (got a list)"
  - name: mapping_for_number
    files: {x.yaml: "robot: {speed: {a: 1}}\n"}
    message: "x.yaml:1:16: robot.speed: expected a number (got a mapping)"
  - name: scalar_for_section
    files: {x.yaml: "arena: 12\n"}
    message: "x.yaml:1:8: arena: expected a mapping (got 12)"
  - name: bool_word
    files: {x.yaml: "output: {rounds: maybe}\n"}
    message: "x.yaml:1:18: output.rounds: expected true or false (got \"maybe\")"
  - name: hex_number
    files: {x.yaml: "robot: {speed: 0x1}\n"}
    message: "x.yaml:1:16: robot.speed: expected a number (got \"0x1\")"
  - name: list_element
    files: {x.yaml: "render:\n  frames_at_s: [1, x]\n"}
    message: "x.yaml:2:20: render.frames_at_s[1]: expected a number (got \"x\")"
  - name: not_mapping
    files: {x.yaml: "- 1\n- 2\n"}
    message: "x.yaml:1:1: expected a mapping of config keys (got a list)"
  - name: unknown_method
    files: {x.yaml: "method: smart\n"}
    message: "x.yaml:1:9: method: unknown name (got \"smart\""
  - name: empty_file
    files: {x.yaml: "\n"}
    message: "x.yaml:1:1: the file is empty"
  - name: empty_yaml
    files: {x.yaml: "# nothing here\n"}
    message: "x.yaml:1:1: the file is empty"
  # a newline or control byte in a value is escaped: the message stays one line
  - name: control_characters_in_value
    files: {x.yaml: "method: \"a\\nb\\x01c\"\n"}
    message: "x.yaml:1:9: method: unknown name (got \"a\\nb\\x01c\""
  - name: binary_file  # a PNG's first bytes
    generate: {x.yaml: {hex: "89504e470d0a1a0a0000000d4948445200000010"}}
    regex: "^x\\.yaml:\\d+:\\d+: "
  - name: nul_bytes
    files: {x.yaml: "seed: 1\x00\x00\n"}
    regex: "^x\\.yaml:1:\\d+: "
  # std::regex recursed once per character and overflowed the stack (a crash) on these
  - name: long_integer
    generate: {x.yaml: {prefix: "swarm: {size: ", text: "1", repeat: 200000, suffix: "}\n"}}
    message: "x.yaml:1:15: swarm.size: out of range (got 111111111111111111111111111111111111111111111111111111111111... (200000 bytes)"
  - name: long_number
    generate: {x.yaml: {prefix: "robot: {speed: ", text: "1", repeat: 200000, suffix: "}\n"}}
    message: "x.yaml:1:16: robot.speed: expected a finite number (got 1111"
  - name: long_key
    generate: {x.yaml: {prefix: "robot:\n  ", text: "k", repeat: 100000, suffix: ": 1\n"}}
    message: "x.yaml:2:100003: YAML syntax error: illegal map value"  # keys stop at 1024 characters
  - name: deep_nesting
    generate: {x.yaml: {prefix: "render: {frames_at_s: ", text: "[", repeat: 100000, suffix: "\n"}}
    regex: "^x\\.yaml:\\d+:\\d+: YAML nested too deeply \\(got more than \\d+ levels, expected a config a few levels deep\\)"
  - name: unknown_option
    run: [check, base.yaml, "--", x]
    message: "unknown option '--'"
  - name: two_files
    run: [check, base.yaml, base.yaml]
    message: "unexpected argument 'base.yaml'"
  - name: show_unknown_key
    files: {x.yaml: "robot: {sped: 1}\n"}
    run: [show, x.yaml]
    message: "x.yaml:1:9: robot.sped: unknown key"
  - name: run_unknown_key
    files: {x.yaml: "robot: {sped: 1}\n"}
    run: [run, x.yaml, -o, out]
    message: "x.yaml:1:9: robot.sped: unknown key"
