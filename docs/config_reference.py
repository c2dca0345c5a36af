"""Write config/README.md, the reference of every key of a config, a case and a scene,
from the JSON schemas of ``workflow/schemas/`` (so the reference cannot drift from what
the workflow checks).

    python docs/config_reference.py           # write config/README.md
    python docs/config_reference.py --check   # exit 1 if config/README.md is out of date

Each row is a key path (``studies.NAME.substrate.softness``; ``NAME`` a name you choose),
what it takes (types, choices, ranges), its default and its meaning, all read from the
schema: ``description``, ``enum``, ``type``, ``minimum``/``maximum`` (exclusive or not),
``default``; ``$ref`` is followed, and the alternatives of ``if``/``then``/``else``,
``allOf``, ``oneOf`` and ``anyOf`` are walked (a key that only one kind of substrate
takes says so).
"""

import argparse
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
SCHEMAS = ROOT / "workflow" / "schemas"
OUTPUT = ROOT / "config" / "README.md"
#: The documents, in order: title, schema file, where such a file lives, how it is used.
DOCUMENTS = (
    ("A study configuration", "config.schema.yaml", "`config/config.yaml`",
     "`snakemake --cores 2` reads it; `--configfile FILE` reads another."),
    ("A case", "case.schema.yaml", "a YAML file",
     "`wetsim solve CASE.yaml -o CASE.nc`; the cases of the accuracy-cost study "
     "(`convergence.cases`) are written the same way. In a study each number may be a list "
     "or a grid instead."),
    ("A scene", "scene.schema.yaml", "`config/scenes/NAME.yaml`",
     "`wetsim plan SCENE.yaml`, `snakemake --cores 2 --config scene=SCENE.yaml`."),
)
HEADER = """# Configuration reference

Every key of a study configuration, a case and a scene: what it takes, its default and
its meaning. This page is generated from the JSON schemas in `workflow/schemas/` by
`python docs/config_reference.py` (a test checks that it is up to date), so it says
what the workflow checks. The code checks the same values again, with cross-field rules
the schemas cannot state (gamma_SL = gamma_SV - cos theta_Y > 0, core < extent, the DFT's
softness range), and names the key and its allowed range in every error.

A number may be written as YAML writes it or as text (`inf`, `.inf`, `1e3`); `inf` is
infinity where a range allows it. `NAME` stands for a name you choose.
"""


class Schemas:
    """The schemas of ``workflow/schemas/``, with ``$ref`` resolved within and across
    files."""

    def __init__(self, folder):
        self.folder = folder
        self.loaded = {}

    def load(self, name):
        if name not in self.loaded:
            self.loaded[name] = yaml.safe_load((self.folder / name).read_text())
        return self.loaded[name]

    def resolve(self, node, current):
        """``(node, file)`` with ``$ref`` followed (the other keys of the node kept)."""
        while isinstance(node, dict) and "$ref" in node:
            target, _, pointer = node["$ref"].partition("#")
            current = target or current
            resolved = self.load(current)
            for part in pointer.strip("/").split("/"):
                if part:
                    resolved = resolved[part]
            node = {**resolved, **{k: v for k, v in node.items() if k != "$ref"}}
        return node, current


def bound(node):
    """The range of a number, as in mathematics, or ''."""
    low, high = node.get("minimum"), node.get("maximum")
    open_low, open_high = node.get("exclusiveMinimum"), node.get("exclusiveMaximum")
    if low is None and high is None and open_low is None and open_high is None:
        return ""
    left = f"[{low:g}" if low is not None else (f"({open_low:g}" if open_low is not None
                                                  else "(-inf")
    right = f"{high:g}]" if high is not None else (f"{open_high:g})" if open_high is not None
                                                    else "inf)")
    return f"{left}, {right}"


def takes(node, schemas, current):
    """What a key takes, in words: its choices, its type and its range (for a definition of
    alternatives, its own description)."""
    if isinstance(node, dict) and "$ref" in node:
        target, where = schemas.resolve({"$ref": node["$ref"]}, current)
        if "description" in target and any(k in target for k in ("oneOf", "anyOf", "if")):
            return " ".join(target["description"].split())
    node, current = schemas.resolve(node, current)
    if "enum" in node:
        return "one of " + ", ".join(f"`{value}`" for value in node["enum"])
    if "const" in node:
        return f"`{node['const']}`"
    for alternatives in ("oneOf", "anyOf"):
        if alternatives in node:
            words = [takes(option, schemas, current) for option in node[alternatives]]
            return "; or ".join(dict.fromkeys(word for word in words if word))
    kinds = node.get("type")
    kinds = [kinds] if isinstance(kinds, str) else list(kinds or [])
    words = []
    if "number" in kinds or "integer" in kinds:
        words.append(("an integer" if "integer" in kinds else "a number")
                     + (f" in {bound(node)}" if bound(node) else ""))
    if "string" in kinds and "number" not in kinds:
        then = schemas.resolve(node.get("then", {}), current)[0] if "if" in node else {}
        words.append(takes(then, schemas, current) if "enum" in then else "text")
    if "boolean" in kinds:
        words.append("`true` or `false`")
    if "array" in kinds and "items" in node:
        item = takes(node["items"], schemas, current)
        words.append("a list of " + {"a number": "numbers", "text": "names"}.get(
            item, item.replace("one of ", "values of ")))
    elif "array" in kinds:
        words.append("a list")
    if "object" in kinds and "properties" in node and "number" in kinds:
        words.append("`{" + " | ".join(node["properties"]) + ": [start, stop, num]}`")
    elif "object" in kinds:
        words.append("a mapping")
    return "; or ".join(words)


def shown(value):
    """A default as YAML writes it (``false``, ``[analytic]``)."""
    return yaml.safe_dump(value, default_flow_style=True).strip().removesuffix("...").strip()


def rows(node, path, schemas, current, condition=""):
    """``(path, takes, default, meaning)`` of every key under ``node``; a required key's path
    is marked."""
    node, current = schemas.resolve(node, current)
    required = set(node.get("required", []))
    out = []
    for key, child in node.get("properties", {}).items():
        resolved, where = schemas.resolve(child, current)
        child_path = f"{path}.{key}" if path else key
        if set(resolved) <= {"const"}:
            continue                            # a branch's restatement of its own condition
        default = resolved.get("default", "")
        meaning = " ".join(str(resolved.get("description", "")).split())
        if condition:
            meaning = f"({condition}) {meaning}".strip()
        out.append((child_path + (" (required)" if key in required else ""),
                    takes(child, schemas, current), f"`{shown(default)}`" if default != "" else "",
                    meaning))
        if "properties" in resolved and "linspace" not in resolved["properties"]:
            out += rows(resolved, child_path, schemas, where)
        out += branches(resolved, child_path, schemas, where)
        extra = resolved.get("additionalProperties")
        if isinstance(extra, dict) and (extra.get("properties") or "$ref" in extra):
            out += rows(extra, f"{child_path}.NAME", schemas, where)
            out += branches(schemas.resolve(extra, where)[0], f"{child_path}.NAME", schemas,
                            where)
    return out


def branches(node, path, schemas, current):
    """The keys of the conditional parts of ``node``: ``if``/``then``/``else`` and the
    ``if``/``then`` pairs of ``allOf`` (a substrate's keys by kind)."""
    out = []
    for part in node.get("allOf", []):
        if "then" in part:
            out += rows(part["then"], path, schemas, current, condition=condition_of(part))
    if "then" in node and "properties" in node.get("then", {}):
        out += rows(node["then"], path, schemas, current)
    if "else" in node:
        alternative, where = schemas.resolve(node["else"], current)
        out += rows(alternative, path, schemas, where)
        out += branches(alternative, path, schemas, where)
    return out


def condition_of(part):
    """``kind: rigid`` for ``{if: {properties: {kind: {const: rigid}}}}``."""
    conditions = part.get("if", {}).get("properties", {})
    return ", ".join(f"{key}: {value['const']}" for key, value in conditions.items()
                     if "const" in value)


def document(schemas):
    """The text of config/README.md."""
    parts = [HEADER]
    for title, name, where, use in DOCUMENTS:
        schema = schemas.load(name)
        parts.append(f"## {title}\n\n{where}: {use}\n\n"
                     f"{' '.join(schema.get('description', '').split())}\n")
        table = ["| key | takes | default | meaning |", "|---|---|---|---|"]
        seen = set()
        for path, what, default, meaning in rows(schema, "", schemas, name):
            if (path, meaning) in seen:
                continue
            seen.add((path, meaning))
            key, _, mark = path.partition(" ")
            what = what.replace("|", "\\|")
            table.append(f"| `{key}` {mark} | {what} | {default} | {meaning} |")
        parts.append("\n".join(table) + "\n")
    return "\n".join(parts)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="exit 1 if config/README.md differs from the schemas' reference")
    args = parser.parse_args(argv)
    text = document(Schemas(SCHEMAS))
    if args.check:
        if OUTPUT.read_text() != text:
            print(f"{OUTPUT} is out of date: run python docs/config_reference.py",
                  file=sys.stderr)
            return 1
        return 0
    OUTPUT.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
