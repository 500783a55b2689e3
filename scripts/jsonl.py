"""Reading the JSONL logs of mpyr's training runs (log.jsonl, eval.jsonl), shared by the plot
scripts: one JSON object per line; a malformed line stops with its file and line number."""
import json
import sys


def read_jsonl(path, required=True):
    """The objects of `path` in order. A missing or empty file stops the script when `required`,
    else gives an empty list."""
    rows = []
    if not path.exists():
        if required:
            sys.exit(f"{path}: missing")
        return rows
    for number, line in enumerate(path.read_text().splitlines(), 1):
        if not line.strip():
            continue
        try:
            rows.append(json.loads(line))
        except json.JSONDecodeError as error:
            sys.exit(f"{path}:{number}: not a JSON object ({error.msg})")
    if required and not rows:
        sys.exit(f"{path}: no iterations logged yet")
    return rows
