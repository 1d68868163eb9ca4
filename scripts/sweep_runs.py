"""A sweep's runs for the table scripts (scripts/*_sweep_table.py): the manifest of `alphred
sweep`'s output folder, one (entry, values, summary) per run, summary None where the run wrote
none; the usage checks of a script taking the folder as its one argument."""
import json
import sys
from pathlib import Path


def runs_or_exit(doc: str):
    """The runs of the folder in sys.argv[1]; exits 2 with doc (bad usage) or a message."""
    if len(sys.argv) != 2:
        print(doc.strip(), file=sys.stderr)
        sys.exit(2)
    root = Path(sys.argv[1])
    manifest = root / "manifest.jsonl"
    if not manifest.is_file():
        print(f"{manifest}: not found (run the sweep first)", file=sys.stderr)
        sys.exit(2)
    out = []
    for line in manifest.read_text().splitlines():
        entry = json.loads(line)
        values = ", ".join(f"{k} {v}" for k, v in entry["values"].items())
        summary = root / entry["dir"] / "summary.json"
        out.append((entry, values, json.loads(summary.read_text()) if summary.is_file() else None))
    return out
