"""Writes python/gearlab/results.py, the typed result classes, from the results schema
(schema/gearlab.results.schema.json, `gearlab schema --results`): one class per analysis kind and per object
of the schema, each field a typed property whose docstring is the schema's description (units included).

    python3 python/gen_results.py            # rewrite python/gearlab/results.py
    python3 python/gen_results.py --check    # exit 1 if it is not what the schema gives

python/tests/test_results_classes.py runs --check, so the classes follow the schema.
"""

import json
import keyword
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
SCHEMA = ROOT / "schema" / "gearlab.results.schema.json"
OUT = ROOT / "python" / "gearlab" / "results.py"

# Names a property may not take: the Mapping methods and the Result methods (their fields stay readable by
# key, `result["values"]`).
TAKEN = {"keys", "items", "values", "get", "to_dict", "to_pandas", "to_xarray", "frames", "plot"}


def camel(name):
    return "".join(p[:1].upper() + p[1:] for p in name.replace("-", "_").split("_"))


def ref_name(ref):
    return ref.rsplit("/", 1)[-1]


class Gen:
    def __init__(self, schema):
        self.defs = schema.get("definitions", {})
        self.kinds = [
            (k["properties"]["kind"]["const"], k)
            for k in schema["properties"]["analyses"]["items"]["oneOf"]
            if "const" in k.get("properties", {}).get("kind", {})
        ]

    def is_object(self, name):
        d = self.defs.get(name, {})
        return "properties" in d

    def enum(self, name):
        d = self.defs.get(name, {})
        consts = [b.get("const") for b in d.get("oneOf", []) + d.get("anyOf", []) if "const" in b]
        if "enum" in d:
            consts = list(d["enum"])
        return consts if consts and all(isinstance(c, str) for c in consts) else None

    def target(self, p):
        """(annotation, class to wrap with or None, how: 'one' | 'many' | None)."""
        if "allOf" in p and len(p["allOf"]) == 1:
            return self.target({**p["allOf"][0], **{k: v for k, v in p.items() if k != "allOf"}})
        if "$ref" in p:
            name = ref_name(p["$ref"])
            if self.is_object(name):
                return f'"{camel(name)}"', camel(name), "one"
            consts = self.enum(name)
            if consts:
                return "Literal[" + ", ".join(json.dumps(c) for c in consts) + "]", None, None
            return "Any", None, None
        for key in ("anyOf", "oneOf"):
            if key in p:
                branches = [b for b in p[key] if b.get("type") != "null"]
                if len(branches) == 1 and len(branches) < len(p[key]):
                    ann, cls, how = self.target(branches[0])
                    return f"Optional[{ann}]", cls, how
                return "Any", None, None
        t = p.get("type")
        types = set(t) if isinstance(t, list) else {t}
        optional = "null" in types
        types.discard("null")
        wrap = (lambda a: f"Optional[{a}]") if optional else (lambda a: a)
        if types == {"number"}:
            return wrap("float"), None, None
        if types == {"integer"}:
            return wrap("int"), None, None
        if types == {"string"}:
            return wrap("str"), None, None
        if types == {"boolean"}:
            return wrap("bool"), None, None
        if types == {"object"}:
            return wrap("Result"), None, None
        if types == {"array"}:
            it = p.get("items")
            if not isinstance(it, dict):
                return wrap("list"), None, None
            ann, cls, how = self.target(it)
            if how == "one":
                return wrap(f'"Records[{cls}]"'), cls, "many"
            base = ann.replace("Optional[", "").rstrip("]") if ann.startswith("Optional[") else ann
            if base in ("float", "int"):
                return wrap("np.ndarray"), None, None
            if base == "np.ndarray":
                return wrap("np.ndarray"), None, None
            return wrap(f"list[{ann}]" if base in ("str", "bool") else "list"), None, None
        return "Any", None, None

    def cls(self, name, schema, doc, kind=None):
        lines = [f"class {name}(Result):", f'    """{doc}"""', ""]
        if kind is not None:
            lines += [f"    kind_name = {kind!r}", ""]
        props = schema.get("properties", {})
        required = set(schema.get("required", []))
        for field, p in props.items():
            if field in TAKEN or keyword.iskeyword(field) or not field.isidentifier():
                continue
            ann, wrap_cls, how = self.target(p)
            desc = (p.get("description") or "").replace("\\", "\\\\").replace('"""', "'''").strip()
            if field not in required and not ann.startswith("Optional[") and field not in ("id", "kind"):
                desc = (desc + " " if desc else "") + "(Absent from some results: then None.)"
                ann = f"Optional[{ann}]"
            lines += ["    @property", f"    def {field}(self) -> {ann}:"]
            if desc:
                lines.append(f'        """{desc}"""')
            call = f"self._field({field!r})" if how is None else f"self._field({field!r}, {wrap_cls}, {how!r})"
            lines.append(f"        return {call}")
            lines.append("")
        return lines

    def module(self):
        out = [
            '"""The typed results of every analysis kind, one class per kind and per object of the results',
            "schema, written by python/gen_results.py from schema/gearlab.results.schema.json (do not edit).",
            "",
            "``report[id]`` is an instance of its kind's class (``CampbellResult`` for a ``campbell``",
            "analysis); each field is a property documented with the schema's description, its units included;",
            "numeric lists are NumPy arrays, lists of objects :class:`gearlab.Records` of their classes.",
            "``report.result(id, gearlab.results.CampbellResult)`` gives the same instance typed for editors.",
            '"""',
            "",
            "from __future__ import annotations",
            "",
            "from typing import Any, Literal, Optional",
            "",
            "import numpy as np",
            "",
            "from . import Records, Result",
            "",
            "",
        ]
        names = []
        for name, d in sorted(self.defs.items()):
            if not self.is_object(name):
                continue
            doc = (d.get("description") or f"A `{name}` of a result.").replace('"""', "'''").strip()
            out += self.cls(camel(name), d, doc) + [""]
            names.append(camel(name))
        kinds = {}
        for kind, s in self.kinds:
            cname = camel(kind) + "Result"
            doc = f"The results of a `{kind}` analysis (results.json's object of it)."
            out += self.cls(cname, s, doc, kind) + [""]
            kinds[kind] = cname
            names.append(cname)
        out.append("#: The class of each kind's results.")
        out.append("KINDS: dict[str, type[Result]] = {")
        out += [f"    {k!r}: {v}," for k, v in kinds.items()]
        out.append("}")
        out.append("")
        out.append("__all__ = [" + ", ".join(repr(n) for n in ["KINDS"] + names) + "]")
        return "\n".join(out).rstrip() + "\n"


def main():
    text = Gen(json.loads(SCHEMA.read_text())).module()
    if "--check" in sys.argv:
        if not OUT.exists() or OUT.read_text() != text:
            print(f"{OUT} is not what the results schema gives: run python3 python/gen_results.py", file=sys.stderr)
            sys.exit(1)
        return
    OUT.write_text(text)


main()
