"""Runs a notebook written by `eulerlab practice --notebook` with nbclient, optionally with its
solution cells replaced, and prints each check cell's outcome as JSON.

    python3 run_notebook.py NOTEBOOK.ipynb [SOLUTIONS.py]

SOLUTIONS.py holds sections that start with a line `# solution-ID`: each replaces the cell
whose id is solution-ID. The notebook is validated against nbformat 4's schema first.
"""
import json
import sys

import nbformat
from nbclient import NotebookClient


def sections(path):
    found, current = {}, None
    for line in open(path, encoding="utf-8"):
        if line.startswith("# solution-"):
            current = line[2:].strip()
            found[current] = []
        elif current:
            found[current].append(line)
    return {key: "".join(lines).strip() + "\n" for key, lines in found.items()}


def main():
    notebook = nbformat.read(sys.argv[1], as_version=4)
    nbformat.validate(notebook)
    if len(sys.argv) > 2:
        replacements = sections(sys.argv[2])
        for cell in notebook.cells:
            if cell.get("id") in replacements:
                cell.source = replacements.pop(cell["id"])
        assert not replacements, f"no cell for {sorted(replacements)}"
    NotebookClient(notebook, timeout=120, kernel_name="python3", allow_errors=True).execute()
    outcome = {}
    for cell in notebook.cells:
        if cell.cell_type != "code":
            continue
        errors = [o for o in cell.outputs if o.output_type == "error"]
        text = "".join(o.get("text", "") for o in cell.outputs if o.output_type == "stream")
        outcome[cell["id"]] = {
            "passed": not errors,
            "text": text,
            "error": f"{errors[0]['ename']}: {errors[0]['evalue']}" if errors else None,
        }
    print(json.dumps(outcome))


if __name__ == "__main__":
    main()
