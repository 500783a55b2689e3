#!/usr/bin/env python3
"""Converts an old MotionPyramid key = value config (.cfg) to TOML, keeping comments and lines.

    python3 scripts/cfg_to_toml.py OLD.cfg > NEW.toml

The same rules as the C++ reader's conversion of stored run files (rl/config_text.cpp,
legacy_to_toml): true/false and TOML numbers stay as they are, comma-separated integers
("256,256") become arrays ([256, 256]), anything else becomes a quoted string ("bf16",
"linear:1:0:150"). The result is checked with Python's tomllib before it is printed.
"""
import json
import re
import sys
import tomllib

LIST = re.compile(r"^\s*-?\d+(\s*,\s*-?\d+)+\s*$")


def convert_value(value: str) -> str:
    try:
        parsed = tomllib.loads("v = " + value)["v"]
        if isinstance(parsed, (bool, int, float)):
            return value
    except tomllib.TOMLDecodeError:
        pass
    if LIST.match(value):
        return "[" + ", ".join(item.strip() for item in value.split(",")) + "]"
    return json.dumps(value)  # a TOML basic string for the text these configs hold


def convert(text: str, name: str) -> str:
    out = []
    for number, line in enumerate(text.splitlines(), start=1):
        content, hash_, comment = line.partition("#")
        if not content.strip():
            out.append(line.rstrip())
            continue
        if "=" not in content:
            sys.exit(f'{name}:{number}: expected "key = value", got "{content.strip()}"')
        key, _, value = content.partition("=")
        converted = f"{key.strip()} = {convert_value(value.strip())}"
        if hash_:
            spaces = content[len(content.rstrip()):] or " "
            converted += spaces + "#" + comment
        out.append(converted)
    result = "\n".join(out) + "\n"
    try:
        tomllib.loads(result)
    except tomllib.TOMLDecodeError as error:
        sys.exit(f"{name}: the conversion is not valid TOML ({error}); please fix it by hand")
    return result


def main() -> None:
    if len(sys.argv) != 2:
        sys.exit("usage: python3 scripts/cfg_to_toml.py OLD.cfg > NEW.toml")
    with open(sys.argv[1], encoding="utf-8") as file:
        sys.stdout.write(convert(file.read(), sys.argv[1]))


if __name__ == "__main__":
    main()
