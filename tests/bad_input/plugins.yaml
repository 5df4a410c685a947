# Method plugins named in configs (docs/extending.md) that cannot be used: refused at load, in
# one located line, before any run starts. The cases that load a real plugin (parameters of the
# wrong type or range, another ABI version, a changed binary) are in tests/plugins.
defaults:
  run: [check, x.yaml]
  absent: [out]
cases:
  - name: missing_library
    files: {x.yaml: "method: {plugin: no/such/libx.so, name: x}\n"}
    message: "x.yaml:1:18: method.plugin: no such file (got "
    regex: "no/such/libx\\.so, expected a plugin library; a relative path starts at the file naming it\\)\n"
  - name: long_library_path_is_named_whole
    # a path is never cut short in a message: a cut path names no file
    files: {x.yaml: "method: {plugin: a_rather_long_folder_name_for_plugins/another_long_folder_name_here/libmy_policy_plugin.so, name: x}\n"}
    message: "/a_rather_long_folder_name_for_plugins/another_long_folder_name_here/libmy_policy_plugin.so, expected a plugin library; a relative path starts at the file naming it)"
  - name: library_is_a_folder
    dirs: [lib.so]
    files: {x.yaml: "method: {plugin: lib.so, name: x}\n"}
    message: "x.yaml:1:18: method.plugin: not a regular file (got "
  - name: library_is_not_elf
    files: {x.yaml: "method: {plugin: lib.so, name: x}\n", lib.so: "not a library\n"}
    message: "lib.so: cannot load the plugin ("
    regex: "^x\\.yaml:1:18: method\\.plugin: /"
  - name: name_missing
    files: {x.yaml: "method: {plugin: lib.so}\n", lib.so: "x"}
    message: "x.yaml:1:9: method.name: missing (expected method: {plugin: lib.so, name: NAME, params: {...}})"
  - name: plugin_missing
    files: {x.yaml: "method: {name: mine}\n"}
    message: "x.yaml:1:9: method.plugin: missing (expected method: {plugin: lib.so, name: NAME, params: {...}})"
  - name: unknown_method_key
    files: {x.yaml: "method: {plugin: lib.so, name: x, colour: red}\n"}
    message: "x.yaml:1:35: method.colour: unknown key (expected one of plugin, name, params, sha256)"
  - name: method_a_list
    files: {x.yaml: "method: [null, well]\n"}
    message: "x.yaml:1:9: method: expected a string (got a list)"
  - name: plugin_not_a_string
    files: {x.yaml: "method: {plugin: [a.so], name: x}\n"}
    message: "x.yaml:1:18: method.plugin: expected a string (got a list)"
  - name: params_for_a_builtin
    files: {x.yaml: "method: null\n"}
    run: [check, x.yaml, method.params.EL=0.3]
    message: "<override>:1:1: method.params.EL: a built-in method takes no method.params (got method null; the built-ins read adaptive, baseline, labella and liu; a plugin method declares its own)"
  - name: swept_missing_library
    files:
      b.yaml: "sweep:\n  method: [null, {plugin: gone.so, name: g}]\nseeds: 1\n"
    run: [check, b.yaml]
    message: "b.yaml:2:27: method.plugin: no such file (got "
  - name: run_refuses_missing_library
    files: {x.yaml: "method: {plugin: gone.so, name: g}\n"}
    run: [run, x.yaml, -o, out]
    message: "x.yaml:1:18: method.plugin: no such file (got "
