#!/usr/bin/env python3
"""Validates YAML files against `battswarm show --schema` with jsonschema (Debian's python3-jsonschema).

Usage: validate_config_schema.py SCHEMA.json (good|bad):FILE.yaml ...
Prints one line per file (ok, or the first schema error) and exits 1 when a good file fails or a
bad file passes; exits 77 when jsonschema or yaml cannot be imported (the test skips then).
YAML is read with YAML 1.2's core schema, as yaml-cpp and the yaml-language-server read it:
PyYAML's default (YAML 1.1) would take `yes` for true and `1e3` for a string.
"""
import json
import re
import sys

try:
    import jsonschema
    import yaml
except ImportError as e:  # the test says which package is missing
    print(f"missing: {e.name}")
    sys.exit(77)


class Yaml12Loader(yaml.SafeLoader):
    pass


# YAML 1.2 core schema: only true/false are booleans, floats include 1e3, no dates or 1:30 sexagesimals
Yaml12Loader.yaml_implicit_resolvers = {
    k: [(tag, rx) for tag, rx in v if tag not in ("tag:yaml.org,2002:bool", "tag:yaml.org,2002:float",
                                                 "tag:yaml.org,2002:int", "tag:yaml.org,2002:timestamp")]
    for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
Yaml12Loader.add_implicit_resolver("tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
                                   list("tTfF"))
Yaml12Loader.add_implicit_resolver("tag:yaml.org,2002:int", re.compile(r"^[-+]?[0-9]+$"), list("-+0123456789"))
Yaml12Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$"),
    list("-+0123456789."))


def main():
    with open(sys.argv[1]) as f:
        schema = json.load(f)
    jsonschema.Draft7Validator.check_schema(schema)  # the schema itself is a valid draft-07 schema
    validator = jsonschema.Draft7Validator(schema)
    failures = 0
    for arg in sys.argv[2:]:
        want, path = arg.split(":", 1)
        with open(path) as f:
            doc = yaml.load(f, Loader=Yaml12Loader)
        errors = sorted(validator.iter_errors(doc), key=lambda e: list(e.absolute_path))
        got = "bad" if errors else "good"
        where = "/".join(str(p) for p in errors[0].absolute_path) if errors else ""
        print(f"{'ok' if got == want else 'WRONG'} {want} {path}" + (f": {where}: {errors[0].message}" if errors else ""))
        failures += got != want
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
