#!/usr/bin/env python3
"""Seeded mutation campaign against the `aerostab` CLI binary (issue 10).

Standard library only (Python 3.11). Every input is generated up front from one
`random.Random(seed)`, so a seed always gives the same inputs in the same order; the runs
may execute in parallel (`--jobs`), the results are reported in input order.

Each run happens in its own folder `OUT/runs/NNNNN/` (the current directory of the child,
every path argument relative to it, TMPDIR pointing inside it), under a memory cap
(RLIMIT_AS), a file-size cap (RLIMIT_FSIZE), no core dumps and a wall-clock timeout that
kills the whole process group. A run folder is deleted after its classification unless the
run failed, in which case its inputs are copied to `OUT/repro/<class>/<id>/` with a `cmd.sh`
that reruns it. The script writes nothing outside OUT (a fresh temp folder by default,
removed at the end unless `--keep` or `--out` is given) and the `--summary` file.

Classes (one run can be in several):
  panic      stderr contains "panicked", or exit code 101
  hang       the run hit --timeout
  slow       a timeout of an input generated to be heavy on purpose (the tool's own
             limits: 150-2000 elements, 10000 speeds): reported, not a failure
  crash      killed by a signal (abort, segfault, stack overflow, SIGKILL); `oom` when the
             memory cap was hit (allocation failure / capacity overflow abort / SIGKILL),
             `fsize` when the file-size cap was hit
  nan        a non-finite number in stdout or in a written output: the tokens NaN, nan,
             inf, -inf, Infinity as a number in text (stdout, CSV, SVG, HTML), a NaN or
             Infinity literal in a JSON output, a non-finite float64 in an .npy matrix
  bad-exit   exit code not in {0, 1, 2} (101, Rust's panic exit, is counted as panic only)
  long-msg   stderr longer than --max-msg bytes (default 2000)
  unnamed    exit 2 with an empty message
  suspect-nan  a NaN-like token in text output when the input itself put such a token in
             a string field (the case name echoed back): for triage, not a failure
  suspect-null a JSON `null` where the reference run of the same command has only numbers
             (serde writes NaN as null): for triage, not a failure
  bad-output a written JSON output that does not parse, or an .npy that cannot be read
  nan-in-msg a NaN/inf token in stderr when no argument held one (a non-finite value that
             reached a message instead of being caught where it arose): for triage
  path-escape a run created files in its folder that it was not asked to (an output
             placed by the case name instead of --out)
  input-removed an input file named on the command line is gone afterwards (`--out .
             --force` replaced the folder holding the case): reported, not a failure
Exit status 0 when there are 0 panics, hangs, crashes, nan and bad exits; else 1.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import copy
import json
import math
import os
import random
import re
import resource
import shlex
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CASES_DIR = ROOT / "cases"

FAILING = ("panic", "hang", "crash", "nan", "bad-exit")
CLASSES = FAILING + ("slow", "long-msg", "unnamed", "bad-output", "path-escape", "nan-in-msg", "suspect-nan",
                     "suspect-null", "input-removed")

NAN_TEXT = re.compile(rb"(?<![A-Za-z0-9_.])[-+]?(?:NaN|nan|inf|Inf|INF|Infinity|infinity)(?![A-Za-z0-9_])")


# ----------------------------------------------------------------------------------------
# JSON writing with raw tokens and duplicate keys

class Raw:
    """A token written verbatim (NaN, 1e999, -0.0, garbage)."""

    def __init__(self, text: str):
        self.text = text


class Pairs:
    """An object written from a list of (key, value), so keys may repeat."""

    def __init__(self, pairs):
        self.pairs = pairs


def dump(v, indent=2, level=0) -> str:
    pad = " " * (indent * (level + 1))
    end = " " * (indent * level)
    if isinstance(v, Raw):
        return v.text
    if isinstance(v, Pairs):
        items = v.pairs
    elif isinstance(v, dict):
        items = list(v.items())
    else:
        items = None
    if items is not None:
        if not items:
            return "{}"
        body = ",\n".join(f"{pad}{json.dumps(k, ensure_ascii=False)}: {dump(x, indent, level + 1)}"
                           for k, x in items)
        return "{\n" + body + "\n" + end + "}"
    if isinstance(v, list):
        if not v:
            return "[]"
        body = ",\n".join(pad + dump(x, indent, level + 1) for x in v)
        return "[\n" + body + "\n" + end + "]"
    if isinstance(v, float):
        if math.isnan(v) or math.isinf(v):
            return "NaN" if math.isnan(v) else ("Infinity" if v > 0 else "-Infinity")
        return repr(v)
    return json.dumps(v, ensure_ascii=False)


# ----------------------------------------------------------------------------------------
# Paths of a case

def leaf_paths(doc, prefix=""):
    """(dotted path, value) of every field, containers included."""
    out = []
    if isinstance(doc, dict):
        for k, v in doc.items():
            p = f"{prefix}.{k}" if prefix else k
            out.append((p, v))
            out.extend(leaf_paths(v, p))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            p = f"{prefix}.{i}"
            out.append((p, v))
            out.extend(leaf_paths(v, p))
    return out


# Fields a shipped case may not carry (optional, defaulted, or of another variant).
EXTRA_PATHS = [
    ("settings.trim.residual_tolerance", 1e-10),
    ("settings.trim.max_newton_iterations", 50),
    ("settings.trim.reuse_jacobian", True),
    ("settings.trim.max_alternations", 30),
    ("settings.trim.alternation_tolerance", 1e-6),
    ("settings.linearize.step_position", 1e-5),
    ("settings.linearize.step_velocity", 1e-5),
    ("settings.linearize.step_angle", 1e-6),
    ("settings.linearize.step_rate", 1e-6),
    ("settings.linearize.max_trim_residual", 1e-7),
    ("settings.modes.dominance", 0.5),
    ("settings.modes.neutral_rate", 1e-6),
    ("settings.tracking.frequency_scale", 1.0),
    ("settings.tracking.min_score", 0.1),
    ("settings.tracking.low_mac", 0.8),
    ("sweep.wind_speeds", [0, 2.5, 5, 10]),
    ("environment.wind.reference_height", 10.0),
    ("environment.wind.exponent", 0.14),
    ("aerostat.added_mass.inertia.lamb.fineness_ratio", 2.4),
    ("aerostat.added_mass.inertia.explicit", [0, 500, 500]),
    ("aerostat.attachment.x", 0.8),
    ("aerostat.fins.list.0.area", 30.0),
    ("aerostat.fins.list.1.lift_slope", 2.0),
    ("aerostat.freeze_rotation", False),
    ("checks.0.zeta", 0.05),
    ("checks.0.tolerance_abs", 0.5),
]

ENUMS = {
    "profile": ["uniform", "power_law"],
    "form": ["inertial", "relative"],
    "damping_rule": ["trim_tension", "element_mass", "moordyn", "kelvin_voigt"],
    "block": ["longitudinal", "lateral"],
    "mode": ["pendulum", "pitch", "roll", "yaw", "axial_spring", "tether_harmonic_1",
             "axial_harmonic_2", "mixed:pitch+roll", "tether_harmonic_0",
             "tether_harmonic_99999999999999999999", "mixed:", "mixed:a+b+c"],
}

NAN_WORDS = ("NaN", "nan", "inf", "-inf", "Infinity", "-Infinity", "+inf", "INF")


def misspell(rng, s: str) -> str:
    if not s:
        return "x"
    ops = [
        lambda t: t.upper(),
        lambda t: t[:-1],
        lambda t: t + "s",
        lambda t: t.replace("_", "-"),
        lambda t: " " + t,
        lambda t: t + " ",
        lambda t: t.capitalize(),
        lambda t: t[::-1],
        lambda t: t.replace("a", "\u0430"),  # Cyrillic a
        lambda t: t + "\u0000",
    ]
    return rng.choice(ops)(s)


# ----------------------------------------------------------------------------------------
# Value vocabularies

def numeric_values(rng, x):
    """Mutations of a number (file form): a Python value or a Raw token."""
    base = float(x) if isinstance(x, (int, float)) and not isinstance(x, bool) else 1.0
    k = rng.randint(1, 15)
    choices = [
        0, 0.0, Raw("-0.0"), -base, -1, 1e-300, -1e-300, 1e300, -1e300, 5e-324,
        1.7976931348623157e308, Raw("NaN"), Raw("nan"), Raw("Infinity"), Raw("-Infinity"),
        Raw("inf"), Raw("1e999"), Raw("-1e999"), base * 10.0 ** k, base * 10.0 ** -k,
        base * (1 + 1e-15), base * rng.uniform(-3, 3), base * rng.choice([0.5, 2, 10, 0.1]),
        Raw("18446744073709551616"), Raw("-9223372036854775809"), 2000, 2001, 1.5, 0.5,
        Raw("1.0e+"), Raw("0x10"), Raw("+1"), Raw("01"), Raw(".5"),
        str(base), "NaN", True, None, [], {}, [base], {"value": base},
    ]
    return rng.choice(choices)


def string_values(rng, s: str, key: str):
    choices = [misspell(rng, s), "", " ", "\t", 0, 1.5, None, True, [s], {"x": s},
               s * rng.choice([2, 100]), "x" * rng.choice([1000, 100000, 1000000]),
               "\u00e9\u4e2d\U0001f600", "\\u0000", "a/b", "../escape", "NaN"]
    if key in ENUMS:
        choices += [rng.choice(ENUMS[key]), misspell(rng, rng.choice(ENUMS[key]))] * 3
    return rng.choice(choices)


def mutate_value(rng, key: str, v):
    if isinstance(v, bool):
        return rng.choice([not v, "true", 1, 0, None, "yes", [v]])
    if isinstance(v, (int, float)):
        return numeric_values(rng, v)
    if isinstance(v, str):
        return string_values(rng, v, key)
    if isinstance(v, list):
        n = rng.choice([0, 1, 2, 4, 50])
        if not v:
            return [1.0] * n
        if rng.random() < 0.5:
            return [copy.deepcopy(v[i % len(v)]) for i in range(n)]
        return rng.choice([[], {}, None, "[]", 1.0, [v], v + v])
    if isinstance(v, dict):
        return rng.choice([{}, [], None, "{}", 1.0, [v], {"unknown_field": 1}])
    return rng.choice([0, "", None, [], {}])


def deep(depth: int, kind: str = "[") -> str:
    if kind == "[":
        return "[" * depth + "]" * depth
    return '{"a":' * depth + "1" + "}" * depth


# ----------------------------------------------------------------------------------------
# Path walking on a case document

def split_path(path: str):
    return [int(p) if p.isdigit() else p for p in path.split(".")]


def get_parent(doc, path, create=True):
    parts = split_path(path)
    cur = doc
    for p in parts[:-1]:
        if isinstance(cur, list):
            if not isinstance(p, int) or p >= len(cur):
                return None, None
            cur = cur[p]
        elif isinstance(cur, dict):
            if p not in cur:
                if not create:
                    return None, None
                cur[p] = {}
            cur = cur[p]
        else:
            return None, None
    return cur, parts[-1]


def set_path(doc, path, value) -> bool:
    parent, last = get_parent(doc, path)
    if parent is None:
        return False
    if isinstance(parent, list):
        if isinstance(last, int) and last < len(parent):
            parent[last] = value
            return True
        return False
    if isinstance(parent, dict):
        parent[last] = value
        return True
    return False


def del_path(doc, path) -> bool:
    parent, last = get_parent(doc, path, create=False)
    if isinstance(parent, dict) and last in parent:
        del parent[last]
        return True
    if isinstance(parent, list) and isinstance(last, int) and last < len(parent):
        del parent[last]
        return True
    return False


def dup_key(doc, path, value):
    """Replace the parent object by Pairs holding the key twice."""
    parts = split_path(path)
    parent, last = get_parent(doc, path, create=False)
    if not isinstance(parent, dict) or last not in parent:
        return False
    pairs = list(parent.items()) + [(last, value)]
    if len(parts) == 1:
        return Pairs(pairs)
    gp, glast = get_parent(doc, ".".join(map(str, parts[:-1])), create=False)
    if gp is None:
        return False
    gp[glast] = Pairs(pairs)
    return True


# ----------------------------------------------------------------------------------------
# Input generation

class Input:
    def __init__(self, idx: int, kind: str):
        self.idx = idx
        self.kind = kind
        self.files: dict[str, bytes] = {}
        self.dirs: list[str] = []
        self.args: list[str] = []
        self.outputs: list[str] = []  # paths (relative) the run may write
        self.echo_risk = False
        self.timeout_scale = 1.0
        self.heavy = False  # deliberately large work (the tool's own limits): a timeout is "slow"
        self.desc = ""


def shipped_cases():
    out = []
    for p in sorted(CASES_DIR.glob("*.json")):
        out.append((p.name, json.loads(p.read_text())))
    return out


WINDS_ONE = ["0", "1", "2", "5", "10", "20"]
WINDS_ONE_BAD = ["-0", "-1", "nan", "NaN", "inf", "-inf", "1e9", "1e300", "1e-300", "1e308",
                 "1.8e308", "abc", "", "5e", "0x10", "1_000", "200", "60", "1000", "+5", " 5",
                 "4.9406564584124654e-324", "-1e-300"]
WINDS_RANGE = ["0:10:2", "0:6:1", "0,2,5", "1,5,10", "0:4:0.5", "2"]
WINDS_RANGE_BAD = ["0:20:0", "5:1:1", "1e9", "-0", "nan", "0:1e9:1e-6", "0:1e300:1e-300",
                   "0,1,1", "1,0", "", ",", "0:20", "0:20:1:1", "inf:inf:1", "0:inf:1",
                   "1e-300:2e-300:1e-300", "-0:1:0.5", "0:1:1e-9", "0:0:1", "0,nan",
                   " 1 , 2 ", "+1,+2", "1e308:1.7e308:1e307", "-1:5:1", "0:20:-1", "a:b:c",
                   "0:1.7976931348623157e308:1e-300", "0:5:nan", "0:5:inf", "0x1", "5,",
                   "0::1", ":::", "0:20:1e-300", "0:1:0.3333333333333333", "1e-320,1e-310",
                   "0:9999:1", "0,1e300"]
PERTURB_OK = ["x=0.1,y=0.1,z=0.1,phi=0.01,theta=0.01,psi=0.01", "x=0.5", "psi=0.1", "y=1,phi=0.05"]
PERTURB_BAD = ["x=1e300", "x=nan", "phi=3.2", "theta=1.5707963267948966", "theta=1.6",
               "theta=-1.5707963", "x=", "=1", "q=1", "x=1,x=2", "", ",", "z=-400", "z=1e6",
               "x=inf", "y=-0", "psi=1e-300", "x=0.1,,y=0.1", "X=0.1", "x = 0.1", "x=0.1;y=1",
               "phi=100", "z=-311.62", "x=1e20,y=1e20"]
DURATIONS_BAD = ["0", "-1", "nan", "inf", "1e-300", "1e300", "abc", "-0", "1e9", "1e6", "5e-324"]
INTERVALS_BAD = ["0", "-0.1", "nan", "1e-300", "1e-9", "1e300", "inf", "abc", "5e-324", "1e-5"]
ELEMENTS_OK = ["5,10", "2,4", "3,6,12", "1,2"]
ELEMENTS_BAD = ["0,5", "2001", "5", "", "5,,10", "-5,10", "5.5,10", "10,5", "5,5",
                "18446744073709551616,5", "1e3,5", " 5 , 10 ", "5;10", "a,b", ",", "1,2001",
                "2000,10", "400,10"]
JOBS = ["0", "1", "2", "256", "257", "-1", "1e3", "99999999999999999999", "two",
        "18446744073709551615", "", "3"]


def pick_case(rng, cases):
    name, doc = rng.choice(cases)
    return name, copy.deepcopy(doc)


def structured_mutation(rng, doc, inp: Input, cases):
    """One mutation of the document; returns the (possibly replaced) document."""
    paths = leaf_paths(doc) + EXTRA_PATHS
    op = rng.choices(
        ["value", "delete", "dup", "add", "enum", "array", "elements", "deep", "longstr",
         "swap_type", "section"],
        weights=[40, 10, 5, 6, 8, 8, 5, 3, 3, 8, 4])[0]
    path, value = rng.choice(paths)
    key = str(split_path(path)[-1])
    if op == "value":
        nv = mutate_value(rng, key, value)
        set_path(doc, path, nv)
        inp.desc += f"{path}={short(nv)}; "
        if isinstance(nv, str) and NAN_TEXT.search(nv.encode("utf-8", "surrogateescape")):
            inp.echo_risk = True
    elif op == "delete":
        del_path(doc, path)
        inp.desc += f"del {path}; "
    elif op == "dup":
        r = dup_key(doc, path, mutate_value(rng, key, value))
        if isinstance(r, Pairs):
            doc = r
        inp.desc += f"dup {path}; "
    elif op == "add":
        parent_path = ".".join(path.split(".")[:-1])
        newkey = rng.choice(["unknown", "Name", "lenght", "x", "", "\u00e9", "extra_field"])
        set_path(doc, (parent_path + "." if parent_path else "") + newkey, rng.choice([1, "a", None, {}]))
        inp.desc += f"add {parent_path}.{newkey}; "
    elif op == "enum":
        k = rng.choice(list(ENUMS))
        targets = [p for p, v in paths if p.split(".")[-1] == k]
        if targets:
            t = rng.choice(targets)
            nv = misspell(rng, rng.choice(ENUMS[k])) if rng.random() < 0.7 else rng.choice(ENUMS[k])
            set_path(doc, t, nv)
            inp.desc += f"{t}={short(nv)}; "
    elif op == "array":
        arrays = [p for p, v in paths if isinstance(v, list)]
        t = rng.choice(arrays)
        parent, last = get_parent(doc, t)
        cur = parent[last] if parent is not None and _has(parent, last) else [0.0]
        choice = rng.choice(["empty", "extend", "shrink", "many", "dupfirst"])
        if not isinstance(cur, list):
            cur = [cur]
        if choice == "empty":
            nv = []
        elif choice == "extend":
            nv = cur + copy.deepcopy(cur[:1] or [0.0])
        elif choice == "shrink":
            nv = cur[:-1]
        elif choice == "many":
            nv = [copy.deepcopy(cur[0]) if cur else 0.0 for _ in range(rng.choice([10, 100, 1000]))]
        else:
            nv = copy.deepcopy(cur[:1]) + cur
        set_path(doc, t, nv)
        inp.desc += f"{t} {choice}; "
    elif op == "elements":
        nv = rng.choice([1, 2, 3, 4, 20, 40, 60, 0, -1, 2001, 2000, 1.5, Raw("10.0"), Raw("1e1"), 300,
                         Raw("18446744073709551615"), "10", 150])
        if nv in (2000, 300, 150):
            inp.timeout_scale, inp.heavy = 3.0, True
            if rng.random() < 0.7:
                nv = 150
        set_path(doc, "tether.elements", nv)
        inp.desc += f"tether.elements={short(nv)}; "
    elif op == "deep":
        d = rng.choice([64, 127, 128, 129, 1000, 100000])
        set_path(doc, path, Raw(deep(d, rng.choice(["[", "{"]))))
        inp.desc += f"{path}=deep{d}; "
    elif op == "longstr":
        t = rng.choice(["name", "description", "aerostat.fins.list.0.name", "checks.0.source",
                        "tether.damping_rule", "aerostat.added_mass.form"])
        nv = rng.choice(["x", "\u00e9", "\U0001f600", "%s%n", "\\"]) * rng.choice([10000, 1000000])
        set_path(doc, t, nv)
        inp.desc += f"{t}=long; "
    elif op == "swap_type":
        nv = rng.choice([str(value), [value], {"v": value}, None, True])
        set_path(doc, path, nv)
        inp.desc += f"{path} type swap; "
    elif op == "section":
        other = rng.choice(cases)[1]
        sec = rng.choice(["environment", "aerostat", "tether", "settings", "sweep", "checks"])
        choice = rng.choice(["swap", "null", "list", "string"])
        nv = {"swap": copy.deepcopy(other.get(sec, {})), "null": None, "list": [], "string": sec}[choice]
        set_path(doc, sec, nv)
        inp.desc += f"{sec} {choice}; "
    return doc


def _has(parent, last):
    return (isinstance(parent, dict) and last in parent) or (
        isinstance(parent, list) and isinstance(last, int) and last < len(parent))


def short(v) -> str:
    s = v.text if isinstance(v, Raw) else repr(v)
    return s if len(s) <= 40 else s[:37] + "..."


def byte_mutation(rng, data: bytes, inp: Input) -> bytes:
    b = bytearray(data)
    op = rng.choice(["truncate", "flip", "insert", "delete", "dupe", "nonutf8", "bom", "nul",
                     "crlf", "replace_digit"])
    n = len(b)
    pos = rng.randrange(max(n, 1))
    if op == "truncate":
        b = b[:pos]
    elif op == "flip":
        for _ in range(rng.choice([1, 1, 2, 8])):
            p = rng.randrange(n)
            b[p] ^= 1 << rng.randrange(8)
    elif op == "insert":
        junk = rng.choice([b"}", b"]", b",", b"\"", b":", b"{", b"[", b"\\", b"/*x*/", b"//",
                           b"NaN", b"1e999", b"\x00", bytes(rng.randrange(256) for _ in range(16))])
        b[pos:pos] = junk
    elif op == "delete":
        del b[pos:pos + rng.randint(1, 64)]
    elif op == "dupe":
        seg = b[pos:pos + rng.randint(1, 200)]
        b[pos:pos] = seg
    elif op == "nonutf8":
        q = data.find(b'"name": "')
        p = q + 9 if q >= 0 and rng.random() < 0.6 else pos
        b[p:p] = rng.choice([b"\xff\xfe", b"\xc3", b"\xed\xa0\x80", b"\x80", b"\xf4\x90\x80\x80"])
    elif op == "bom":
        b = bytearray(b"\xef\xbb\xbf") + b
    elif op == "nul":
        b = b + b"\x00"
    elif op == "crlf":
        b = bytearray(bytes(b).replace(b"\n", b"\r\n"))
    else:
        digits = [i for i, c in enumerate(b) if 48 <= c <= 57]
        if digits:
            p = rng.choice(digits)
            b[p:p + 1] = rng.choice([b"9" * 400, b"e999", b"-", b".", b"e-400", b"0000"])
    inp.desc += f"bytes:{op}@{pos}; "
    return bytes(b)


def set_value_texts(rng, value, key):
    """--set VALUE texts for a field of this current value."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        k = rng.randint(1, 15)
        vals = ["0", "-0", "-0.0", str(-value), "1e-300", "1e300", "-1e300", "NaN", "nan", "inf",
                "-inf", "Infinity", "1e999", repr(float(value) * 10.0 ** k),
                repr(float(value) * 10.0 ** -k), "18446744073709551616", "2001", "1.5", "true",
                '"5"', "[]", "{}", "null", "", "0x10", "5e-324", "1.7976931348623157e308"]
    elif isinstance(value, str):
        vals = [misspell(rng, value), '""', '" "', "5", "null", "[]", "x" * 100000,
                "\u00e9\U0001f600", "NaN", '"NaN"'] + ENUMS.get(key, [])
    elif isinstance(value, bool):
        vals = ["false", "true", "1", "yes", "null", '"true"']
    elif isinstance(value, list):
        vals = ["[]", "[1]", "[1,2,3,4]", "[", "[1,", "null", json.dumps(value * 2),
                "[NaN]", "[1e999]", deep(200), "[" + ",".join(["1"] * 20000) + "]"]
    else:
        vals = ["{}", "[]", "null", "{", '{"x":1}', deep(200, "{"), deep(127, "{")]
    vals += [deep(rng.choice([10, 128, 129, 50000]))]
    v = rng.choice(vals)
    return v


def gen_set_args(rng, doc, inp: Input):
    paths = leaf_paths(doc) + EXTRA_PATHS
    args = []
    for _ in range(rng.choice([1, 1, 1, 2, 3])):
        r = rng.random()
        if r < 0.8:
            path, value = rng.choice(paths)
            key = str(split_path(path)[-1])
            v = set_value_texts(rng, value, key)
            args.append(f"{path}={v}")
        else:
            args.append(rng.choice([
                "=5", "tether.length", "tether..length=1", ".tether=1", "tether.length.x=1",
                "aerostat.fins.list.9.name=x", "aerostat.fins.list.-1.name=x",
                "aerostat.fins.list.18446744073709551616.name=x", "checks.0.mode=",
                "a." * rng.choice([30000, 60000]) + "b=1", "tether." + "x." * 20000 + "y=1",
                "tether.length=1=2", " tether.length =5", "TETHER.LENGTH=5", "tether.length\u0000=5",
                "aerostat.fins.list.0=null", "aerostat.fins.list=null", "settings=null",
                "checks=[]", "sweep={}", "sweep.wind_speeds=[]", "name=", "name=../escape",
                "aerostat.fins.list.0.position.3=1", "aerostat.fins.list.0.position.0.x=1",
                os.fsdecode(b"name=\xff\xfe"), "environment.wind={\"profile\":\"power_law\"}",
                "environment.wind.profile=power_law",
            ]))
    for a in args:
        if NAN_TEXT.search(a.split("=", 1)[-1].encode("utf-8", "surrogateescape")):
            inp.echo_risk = True
        if "../" in a or "/" in a.split("=", 1)[-1]:
            inp.echo_risk = inp.echo_risk
    out = []
    for a in args:
        out += ["--set", a]
    inp.desc += "set " + " ".join(short(a) for a in args) + "; "
    return out


def command_args(rng, cmd: str, inp: Input, bad: bool, doc_for_paths):
    """The arguments after the case file(s), normal (bad=False) or mutated."""
    a: list[str] = []

    def maybe(p):
        return bad and rng.random() < p

    if cmd in ("analyze", "simulate", "converge"):
        a += ["--wind", rng.choice(WINDS_ONE_BAD) if maybe(0.6) else rng.choice(WINDS_ONE)]
    if cmd == "analyze":
        if rng.random() < 0.5:
            p = rng.choice(["a.json", "sub/missing/a.json", "", ".", "case.json/a.json", "a.json"]) if maybe(0.4) else "a.json"
            a += ["--json", p]
            inp.outputs.append(p)
        if rng.random() < 0.3:
            p = rng.choice(["m.npy", "m", "case.json/x.npy", ".", "mdir/m.npy", "clash.npy"]) if maybe(0.5) else "m.npy"
            if p == "clash.npy":
                inp.dirs.append("clash.states.json")
            a += ["--export-matrix", p]
            inp.outputs.append(p)
        if rng.random() < 0.15:
            a += ["--fd-study"]
    elif cmd in ("sweep", "compare", "scan"):
        w = rng.choice(WINDS_RANGE_BAD) if maybe(0.5) else rng.choice(WINDS_RANGE)
        if rng.random() < 0.9 or bad:
            a += ["--wind", w]
        if w in ("0:9999:1",):
            inp.timeout_scale, inp.heavy = 3.0, True
    if cmd == "compare":
        nvar = rng.choice([0, 1, 1, 2])
        for _ in range(nvar):
            if maybe(0.5):
                v = rng.choice(["v:tether.length=100", "v:", ":tether.length=100", "v", "v:k",
                                "v:tether.length=nan", "a:tether.length=100,b=2",
                                "a/b:tether.length=100", "../x:tether.length=100",
                                "x" * 5000 + ":tether.length=100", "v:tether.length=100,,",
                                "v:aerostat.added_mass.form=relative", "v:name=NaN",
                                "v:tether.length=100:200", "v:=1"])
            else:
                v = rng.choice(["rel:aerostat.added_mass.form=relative", "short:tether.length=100",
                                "p7:aerostat.attachment.pitch_deg=-7"])
            if NAN_TEXT.search(v.encode()):
                inp.echo_risk = True  # the variant name is echoed
            a += ["--set-variant", v]
        if rng.random() < 0.4:
            at = rng.choice(["1,5", "7", "nan", "", "0:20:5", "-1", "1e300", "0", "2,2", "0:10:2"]) if maybe(0.6) else "2"
            a += ["--at", at]
    if cmd == "simulate":
        if rng.random() < 0.6 or bad:
            a += ["--perturb", rng.choice(PERTURB_BAD) if maybe(0.5) else rng.choice(PERTURB_OK)]
        d = rng.choice(DURATIONS_BAD) if maybe(0.3) else rng.choice(["5", "10", "20"])
        i = rng.choice(INTERVALS_BAD) if maybe(0.3) else rng.choice(["0.5", "1", "0.1"])
        a += ["--duration", d, "--interval", i]
    if cmd == "converge":
        e = rng.choice(ELEMENTS_BAD) if maybe(0.5) else rng.choice(ELEMENTS_OK)
        if e in ("2000,10", "400,10"):
            inp.timeout_scale, inp.heavy = 3.0, True
        a += ["--elements", e]
        if rng.random() < 0.4:
            a += ["--json", "cv.json"]
            inp.outputs.append("cv.json")
    if cmd == "check":
        if rng.random() < 0.5:
            p = rng.choice(["c.json", "", ".", "case.json/c.json"]) if maybe(0.3) else "c.json"
            a += ["--json", p]
            inp.outputs.append(p)
    if cmd == "scan":
        paths = [p for p, v in leaf_paths(doc_for_paths) + EXTRA_PATHS
                 if isinstance(v, (int, float)) and not isinstance(v, bool)]
        nparam = rng.choice([0, 1, 1, 1, 2, 2, 3]) if bad else rng.choice([1, 1, 2])
        for _ in range(nparam):
            p = rng.choice(paths)
            if maybe(0.5):
                rg = rng.choice(["0:20:0", "1:0:1", "1e300:1e300:1", "0:1e300:1e-300",
                                 "-1e308:1e308:1e307", "nan:1:1", "0:1:inf", "0:1", "",
                                 "-1.7976931348623157e308:1.7976931348623157e308:1",
                                 "0:10000:1", "5:5:1", "-0:0:1"])
                text = rng.choice([f"{p}={rg}", f"{p}={rg}", "x", "=0:1:1", "foo.bar=1:2:1",
                                   "aerostat.fins.list.0.position=0:1:1", "tether.elements=1:5:1",
                                   "tether.elements=1.5:3:1", "name=1:2:1", f"{p}=0:1:1=2",
                                   "tether.damping_rule=0:1:1", "settings.trim.max_newton_iterations=0:2:1"])
                if "0:10000:1" in text:
                    inp.timeout_scale, inp.heavy = 3.0, True
            else:
                v = dict(leaf_paths(doc_for_paths) + EXTRA_PATHS).get(p, 1.0)
                v = float(v) if isinstance(v, (int, float)) else 1.0
                lo, hi = sorted([v * 0.8, v * 1.2]) if v else (0.0, 1.0)
                text = f"{p}={lo!r}:{hi!r}:{(hi - lo) / 2 or 1.0!r}"
            a += ["--param", text]
    if cmd in ("sweep", "compare", "scan", "simulate"):
        o = rng.choice(["out", "out/deep/er", "", "case.json", "case.json/x", "junk", ".",
                        "out2"]) if maybe(0.4) else "out"
        if o == "junk":
            inp.dirs.append("junk")
            inp.files["junk/keep.txt"] = b"not a report\n"
        a += ["--out", o]
        inp.outputs.append(o)
        if cmd == "sweep" and rng.random() < 0.2:
            a += ["--all-modes"]
        if rng.random() < 0.2:
            a += ["--force"]
    if cmd in ("sweep", "compare", "scan") and rng.random() < 0.4:
        a += ["--jobs", rng.choice(JOBS) if maybe(0.5) else rng.choice(["1", "2", "0"])]
    if cmd == "bench":
        a += ["--elements", rng.choice(["2,3", "5", "0", "2001", ""]) if maybe(0.5) else "2,5",
              "--sweep-up-to", rng.choice(["0", "2", "-1", "abc"]) if maybe(0.5) else "2"]
    if bad and rng.random() < 0.08:
        a += [rng.choice(["--bogus", "--wind", "--", "-h", "--json", "--set", "extra-positional",
                          "--wind=5", "--wind=-5"])]
    return a


COMMANDS_NORMAL = (["analyze"] * 50 + ["sweep"] * 12 + ["check"] * 10 + ["simulate"] * 8 +
                   ["converge"] * 8 + ["compare"] * 6 + ["scan"] * 5 + ["bench"] * 1)


def safe_name(doc) -> bool:
    n = doc.get("name") if isinstance(doc, dict) else None
    return isinstance(n, str) and re.fullmatch(r"[A-Za-z0-9_.-]{1,64}", n) is not None and ".." not in n


def case_bytes(doc) -> bytes:
    return dump(doc).encode("utf-8", "surrogatepass") + b"\n"


def generate(idx: int, rng: random.Random, cases) -> Input:
    kind = rng.choices(["file", "bytes", "set", "args", "special"], weights=[30, 12, 25, 28, 5])[0]
    inp = Input(idx, kind)
    cname, doc = pick_case(rng, cases)
    inp.desc = f"{cname}: "
    cmd = rng.choice(COMMANDS_NORMAL)
    if kind == "args" and rng.random() < 0.5:  # argument attacks spread over every command
        cmd = rng.choice(["analyze", "sweep", "compare", "check", "simulate", "converge", "scan"])
    extra: list[str] = []
    data: bytes
    if kind == "file":
        for _ in range(rng.choice([1, 1, 1, 2, 3])):
            doc = structured_mutation(rng, doc, inp, cases)
        data = case_bytes(doc)
    elif kind == "bytes":
        data = case_bytes(doc)
        for _ in range(rng.choice([1, 1, 2])):
            data = byte_mutation(rng, data, inp)
    elif kind == "set":
        data = case_bytes(doc)
        extra = gen_set_args(rng, doc, inp)
    elif kind == "args":
        data = case_bytes(doc)
    else:
        # The special attacks edit single-tether sections (fins, tether elements).
        if "network" in doc:
            singles = [c for c in cases if "network" not in c[1]]
            cname, doc = singles[rng.randrange(len(singles))]
            doc = copy.deepcopy(doc)
            inp.desc = f"{cname}: "
        sp = rng.choice(["deepfile", "hugefile", "empty", "traversal", "manyfins", "manysets",
                         "notjson", "dirascase", "missing", "nonutf8arg", "limits"])
        inp.desc += f"special:{sp}; "
        if sp == "deepfile":
            data = (deep(rng.choice([200, 10000, 1000000]), rng.choice(["[", "{"]))).encode()
        elif sp == "hugefile":
            doc["description"] = "y" * 20_000_000
            data = case_bytes(doc)
        elif sp == "empty":
            data = rng.choice([b"", b" ", b"{}", b"null", b"[]", b"0", b"\"\""])
        elif sp == "traversal":
            doc["name"] = rng.choice(["../escaped", "a/b", "..", ".", ""])
            data = case_bytes(doc)
            cmd = rng.choice(["sweep", "simulate", "compare", "scan"])
            inp.args = [cmd, "case.json"] + traversal_args(cmd, doc)
            inp.files["case.json"] = data
            return inp
        elif sp == "manyfins":
            fin = doc["aerostat"]["fins"]["list"][0]
            lst = []
            for k in range(rng.choice([50, 1000, 20000])):
                f = copy.deepcopy(fin)
                f["name"] = f"fin{k}"
                lst.append(f)
            doc["aerostat"]["fins"]["list"] = lst
            data = case_bytes(doc)
        elif sp == "manysets":
            data = case_bytes(doc)
            for k in range(rng.choice([100, 3000])):
                extra += ["--set", f"tether.length={300 + k % 7}"]
        elif sp == "notjson":
            data = rng.choice([b"\x7fELF\x02\x01", b"name: baseline\n", b"<xml/>", bytes(range(256))])
        elif sp == "dirascase":
            inp.dirs.append("case.json")
            data = b""
        elif sp == "missing":
            data = b""
            inp.args = [cmd if cmd != "bench" else "analyze", "nope.json"] + (["--wind", "1"] if cmd in ("analyze", "simulate", "converge", "bench") else [])
            return inp
        elif sp == "nonutf8arg":
            data = case_bytes(doc)
            extra = rng.choice([["--set", os.fsdecode(b"name=\xff")], ["--wind", os.fsdecode(b"\xff")],
                                ["--set", os.fsdecode(b"tether.length=\xc3")]])
            if cmd in ("analyze", "simulate", "converge") and extra[0] == "--wind":
                pass
        else:  # limits: large element counts, few speeds
            doc["tether"]["elements"] = rng.choice([200, 300, 500, 2000])
            data = case_bytes(doc)
            inp.timeout_scale, inp.heavy = 3.0, True
            cmd = "analyze"
        if sp != "dirascase":
            inp.files["case.json"] = data
        inp.args = [cmd, "case.json"] + extra + command_args(rng, cmd, inp, False, doc if isinstance(doc, dict) else cases[0][1])
        return inp
    inp.files["case.json"] = data
    bad = kind == "args"
    pathdoc = doc if isinstance(doc, dict) else cases[0][1]
    if cmd == "compare":
        files = ["case.json"]
        if rng.random() < 0.4:
            other = copy.deepcopy(rng.choice(cases)[1])
            inp.files["case1.json"] = case_bytes(other)
            files.append("case1.json")
        if rng.random() < 0.05:
            files.append("case.json")
        inp.args = ["compare"] + files + extra + command_args(rng, cmd, inp, bad, pathdoc)
        if kind != "args" and "--set-variant" not in inp.args and len(files) == 1:
            inp.args += ["--set-variant", "rel:aerostat.added_mass.form=relative"]
    elif cmd == "check":
        target = "case.json"
        if rng.random() < 0.3:
            inp.dirs.append("cases")
            inp.files["cases/a.json"] = inp.files.pop("case.json")
            if rng.random() < 0.5:
                inp.files["cases/b.json"] = case_bytes(rng.choice(cases)[1])
            if rng.random() < 0.3:
                inp.files["cases/notes.txt"] = b"not a case"
            if rng.random() < 0.2:
                inp.dirs.append("cases/sub")
            target = "cases"
        targets = [target] + (["missing.json"] if bad and rng.random() < 0.2 else [])
        inp.args = ["check"] + targets + extra + command_args(rng, cmd, inp, bad, pathdoc)
    else:
        inp.args = [cmd, "case.json"] + extra + command_args(rng, cmd, inp, bad, pathdoc)
    # Default output folder only when the case name is safe (it then lands in reports/).
    if cmd in ("sweep", "simulate", "scan", "compare") and rng.random() < 0.05 and kind in ("set", "args", "file") \
            and isinstance(doc, dict) and safe_name(doc) and not any(a.startswith("name") for a in extra):
        if "--out" in inp.args:
            k = inp.args.index("--out")
            del inp.args[k:k + 2]
    return inp


def traversal_args(cmd, doc):
    if cmd == "sweep":
        return ["--wind", "0,5"]
    if cmd == "simulate":
        return ["--wind", "5", "--duration", "2", "--interval", "1"]
    if cmd == "compare":
        return ["--wind", "0,5", "--set-variant", "r:aerostat.added_mass.form=relative"]
    return ["--wind", "0,5", "--param", "tether.length=100:200:100"]


# ----------------------------------------------------------------------------------------
# Running

SPAWN_LOCK = threading.Lock()


def limits(mem_bytes: int, fsize: int):
    def apply():
        resource.setrlimit(resource.RLIMIT_AS, (mem_bytes, mem_bytes))
        resource.setrlimit(resource.RLIMIT_FSIZE, (fsize, fsize))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    return apply


def prepare(run_dir: Path, inp: Input):
    run_dir.mkdir(parents=True)
    (run_dir / "tmp").mkdir()
    for d in inp.dirs:
        (run_dir / d).mkdir(parents=True, exist_ok=True)
    for rel, data in inp.files.items():
        p = run_dir / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_bytes(data)


def run_one(inp: Input, cfg) -> dict:
    run_dir = cfg.runs / f"{inp.idx:05d}"
    prepare(run_dir, inp)
    inp.args = [a.replace("\0", "\\0") for a in inp.args]  # argv cannot hold NUL
    before = {p.relative_to(run_dir) for p in run_dir.rglob("*")}
    env = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "TMPDIR": str(run_dir / "tmp"),
           "HOME": str(run_dir / "tmp"), "LC_ALL": "C.UTF-8", "RUST_BACKTRACE": "0"}
    timeout = cfg.timeout * inp.timeout_scale
    t0 = time.monotonic()
    timed_out = False
    # stdout and stderr live beside the run folder, not in it: `--out . --force` may replace it.
    out_path, err_path = std_paths(cfg, inp)
    with open(out_path, "wb") as so, open(err_path, "wb") as se:
        try:
            with SPAWN_LOCK:
                proc = subprocess.Popen([cfg.bin] + inp.args, cwd=run_dir, stdout=so, stderr=se,
                                        stdin=subprocess.DEVNULL, env=env, start_new_session=True,
                                        preexec_fn=limits(cfg.mem, cfg.fsize))
        except OSError as e:  # E2BIG: not the binary's fault
            shutil.rmtree(run_dir, ignore_errors=True)
            for p in (out_path, err_path):
                p.unlink(missing_ok=True)
            return {"id": inp.idx, "kind": inp.kind, "desc": inp.desc, "args": inp.args, "exit": None,
                    "wall_s": 0.0, "timeout": False, "signal": None, "stderr_head": f"spawn: {e}",
                    "classes": [], "notes": ["not run"]}
        try:
            rc = proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            timed_out = True
            os.killpg(proc.pid, signal.SIGKILL)
            rc = proc.wait()
    wall = time.monotonic() - t0
    stdout = read_head(out_path, 8 << 20)
    stderr = read_head(err_path, 1 << 20)
    stderr_len = err_path.stat().st_size
    rec = {"id": inp.idx, "kind": inp.kind, "desc": inp.desc, "args": inp.args,
           "exit": rc, "wall_s": round(wall, 3), "timeout": timed_out,
           "signal": signal.Signals(-rc).name if rc < 0 and -rc in signal.Signals._value2member_map_ else None,
           "stderr_head": stderr[:400].decode("utf-8", "replace"), "classes": [], "notes": []}
    classify(rec, inp, run_dir, stdout, stderr, stderr_len, before, cfg)
    if rec["classes"]:
        save_repro(rec, inp, run_dir, cfg)
    shutil.rmtree(run_dir, ignore_errors=True)
    force_rmtree(run_dir)
    for p in (out_path, err_path):
        p.unlink(missing_ok=True)
    return rec


def std_paths(cfg, inp: Input):
    return cfg.runs / f"{inp.idx:05d}.stdout", cfg.runs / f"{inp.idx:05d}.stderr"


def force_rmtree(p: Path):
    if p.exists():
        for root, dirs, _ in os.walk(p):
            for d in dirs:
                try:
                    os.chmod(os.path.join(root, d), 0o700)
                except OSError:
                    pass
        shutil.rmtree(p, ignore_errors=True)


def read_head(p: Path, n: int) -> bytes:
    try:
        with open(p, "rb") as f:
            return f.read(n)
    except OSError:
        return b""


def classify(rec, inp, run_dir, stdout, stderr, stderr_len, before, cfg):
    c = rec["classes"]
    rc = rec["exit"]
    if rec["timeout"]:
        c.append("slow" if inp.heavy else "hang")
    elif rc < 0:
        c.append("crash")
        if b"memory allocation" in stderr or b"capacity overflow" in stderr or rc == -signal.SIGKILL:
            rec["notes"].append("oom")
        if rc == -signal.SIGXFSZ:
            rec["notes"].append("fsize")
        if b"stack overflow" in stderr:
            rec["notes"].append("stack overflow")
    if b"panicked" in stderr or rc == 101:
        c.append("panic")
    if rc not in (0, 1, 2, 101) and rc >= 0:  # 101 is counted as panic
        c.append("bad-exit")
    if stderr_len > cfg.max_msg:
        c.append("long-msg")
    # The tool's own non-finite catches ("is not finite (NaN)", "got inf") are the contract.
    m = NAN_TEXT.search(re.sub(rb"not finite \((NaN|-?inf)\)|got -?inf|`-?inf`|`NaN`", b"", stderr))
    if m and not inp.echo_risk and not NAN_TEXT.search(" ".join(inp.args).encode("utf-8", "surrogateescape")):
        c.append("nan-in-msg")
        rec["notes"].append(f"{m.group().decode()!r} in stderr")
    if rc == 2:
        msg = stderr.strip()
        if msg.startswith(b"error:"):
            msg = msg[6:].strip()
        if not msg:
            c.append("unnamed")
    # Non-finite numbers in stdout and in every file the run wrote.
    hits = []
    if NAN_TEXT.search(stdout):
        hits.append(("stdout", NAN_TEXT.search(stdout).group().decode(), False))
    after = [p for p in run_dir.rglob("*") if p.relative_to(run_dir) not in before and p.is_file()]
    suspect_null = []
    for p in after:
        rel = str(p.relative_to(run_dir))
        if rel.startswith(".std") or rel.startswith("tmp"):
            continue
        try:
            data = read_head(p, 64 << 20)
        except OSError:
            continue
        if p.suffix == ".json":
            try:
                doc = json.loads(data.decode("utf-8"), parse_constant=lambda t: float(t))
            except (ValueError, UnicodeDecodeError) as e:
                c.append("bad-output") if "bad-output" not in c else None
                rec["notes"].append(f"{rel}: not JSON ({str(e)[:80]})")
                continue
            bad = first_nonfinite(doc)
            if bad:
                hits.append((rel, bad, True))
            ref = cfg.reference.get((rec["args"][0] if rec["args"] else "", p.name))
            if ref is not None:
                n = nulls_in_numeric(doc, ref)
                if n:
                    suspect_null.append(f"{rel}: {n}")
        elif p.suffix == ".npy":
            why = npy_nonfinite(data)
            if why == "unreadable":
                c.append("bad-output") if "bad-output" not in c else None
                rec["notes"].append(f"{rel}: unreadable npy")
            elif why:
                hits.append((rel, why, True))
        elif p.suffix in (".csv", ".svg", ".html", ".txt"):
            m = NAN_TEXT.search(data)
            if m:
                hits.append((rel, m.group().decode(), False))
    for where, tok, exact in hits:
        if exact or not inp.echo_risk:
            if "nan" not in c:
                c.append("nan")
        elif "suspect-nan" not in c:
            c.append("suspect-nan")
        rec["notes"].append(f"non-finite {tok!r} in {where}")
    # Only files named on the command line count: `--out junk --force` replacing a junk
    # folder is what --force is for, `--out . --force` deleting the case file is not.
    gone = sorted(rel for rel in inp.files if rel in inp.args and not (run_dir / rel).exists())
    if gone:
        c.append("input-removed")
        rec["notes"].append(f"input files removed by the run: {gone[:5]}")
    if suspect_null:
        c.append("suspect-null")
        rec["notes"].append("null where the reference has numbers: " + "; ".join(suspect_null)[:300])
    # Entries the run created that it was not asked to (outputs, reports/ of a default --out).
    allowed = set()
    for o in inp.outputs:
        for q in (o, o + ".states.json"):
            if Path(q).parts:
                allowed.add(Path(q).parts[0])
        try:
            allowed.add(Path(o).with_suffix(".states.json").parts[0])
        except (ValueError, IndexError):
            pass
    allowed |= {"reports", "tmp", ".stdout", ".stderr"}
    top = {p.relative_to(run_dir).parts[0] for p in after} | {
        p.relative_to(run_dir).parts[0] for p in run_dir.iterdir()}
    top -= {str(Path(x).parts[0]) for x in before}
    stray = sorted(t for t in top if t not in allowed and not t.startswith("."))
    stray_dot = sorted(t for t in top if t.startswith(".") and t not in allowed)
    # An output of `.` (or anything naming the run folder itself) allows every entry.
    whole = any((run_dir / o).resolve() == run_dir.resolve() for o in inp.outputs)
    if (stray or stray_dot) and not whole:
        c.append("path-escape")
        rec["notes"].append(f"unexpected entries {stray + stray_dot}")


def first_nonfinite(v, path="$"):
    if isinstance(v, float) and not math.isfinite(v):
        return f"{v} at {path}"
    if isinstance(v, dict):
        for k, x in v.items():
            r = first_nonfinite(x, f"{path}.{k}")
            if r:
                return r
    if isinstance(v, list):
        for i, x in enumerate(v):
            r = first_nonfinite(x, f"{path}[{i}]")
            if r:
                return r
    return None


def npy_nonfinite(data: bytes):
    try:
        if data[:6] != b"\x93NUMPY":
            return "unreadable"
        major = data[6]
        if major == 1:
            hlen = struct.unpack("<H", data[8:10])[0]
            start = 10 + hlen
        else:
            hlen = struct.unpack("<I", data[8:12])[0]
            start = 12 + hlen
        header = data[start - hlen:start].decode("latin1")
        if "'<f8'" not in header:
            return "unreadable"
        body = data[start:]
        n = len(body) // 8
        for (x,) in struct.iter_unpack("<d", body[:n * 8]):
            if not math.isfinite(x):
                return f"{x} in matrix"
        return None
    except (struct.error, IndexError, UnicodeDecodeError):
        return "unreadable"


def norm_paths(v, path="", out=None):
    """normalized path -> set of kinds ('num', 'null', ...)."""
    if out is None:
        out = {}
    if isinstance(v, dict):
        for k, x in v.items():
            norm_paths(x, f"{path}.{k}", out)
    elif isinstance(v, list):
        for x in v:
            norm_paths(x, f"{path}[]", out)
    else:
        kind = "null" if v is None else ("num" if isinstance(v, (int, float)) and not isinstance(v, bool) else "other")
        out.setdefault(path, set()).add(kind)
    return out


def nulls_in_numeric(doc, ref) -> str:
    mine = norm_paths(doc)
    bad = [p for p, kinds in mine.items() if "null" in kinds and ref.get(p) == {"num"}]
    return ", ".join(sorted(bad)[:5])


def build_reference(cfg):
    """Run each command once on the shipped baseline; remember each JSON output's numeric paths."""
    ref_dir = cfg.work / "reference"
    ref_dir.mkdir()
    base = (CASES_DIR / "baseline.json").read_bytes()
    (ref_dir / "case.json").write_bytes(base)
    runs = {
        "analyze": [["analyze", "case.json", "--wind", w, "--json", f"a{w}.json"] for w in ("0", "1", "5", "20")],
        "sweep": [["sweep", "case.json", "--wind", "0:20:2", "--out", "s"]],
        "check": [["check", "case.json", "--json", "c.json"]],
        "simulate": [["simulate", "case.json", "--wind", "5", "--duration", "5", "--out", "sim"]],
        "converge": [["converge", "case.json", "--wind", "5", "--elements", "5,10", "--json", "cv.json"]],
        "compare": [["compare", "case.json", "--set-variant", "r:aerostat.added_mass.form=relative",
                     "--wind", "0:10:2", "--out", "cmp"]],
        "scan": [["scan", "case.json", "--param", "tether.length=100:300:100", "--wind", "0:10:5", "--out", "sc"]],
    }
    ref = {}
    for cmd, lst in runs.items():
        for args in lst:
            subprocess.run([cfg.bin] + args, cwd=ref_dir, stdout=subprocess.DEVNULL,
                           stderr=subprocess.DEVNULL, timeout=120)
        for p in ref_dir.rglob("*.json"):
            if p.name == "case.json":
                continue
            name = "a.json" if cmd == "analyze" and p.name.startswith("a") else p.name
            try:
                doc = json.loads(p.read_text())
            except (ValueError, OSError):
                continue
            merged = ref.setdefault((cmd, name), {})
            for k, kinds in norm_paths(doc).items():
                merged.setdefault(k, set()).update(kinds)
            p.unlink()
    shutil.rmtree(ref_dir, ignore_errors=True)
    return ref


REPRO_LOCK = threading.Lock()


def save_repro(rec, inp, run_dir, cfg):
    for cls in rec["classes"]:
        with REPRO_LOCK:
            n = cfg.repro_count.setdefault(cls, 0)
            if n >= 20:
                continue
            cfg.repro_count[cls] = n + 1
        dest = cfg.repro / cls / f"{inp.idx:05d}"
        dest.mkdir(parents=True, exist_ok=True)
        for d in inp.dirs:
            (dest / d).mkdir(parents=True, exist_ok=True)
        for rel, data in inp.files.items():
            p = dest / rel
            p.parent.mkdir(parents=True, exist_ok=True)
            p.write_bytes(data)
        cmd = "cd " + shlex.quote(str(dest)) + " && " + shlex.join([str(cfg.bin)] + inp.args)
        (dest / "cmd.sh").write_bytes(("#!/bin/sh\n" + cmd + "\n").encode("utf-8", "surrogateescape"))
        (dest / "stderr.txt").write_bytes(read_head(std_paths(cfg, inp)[1], 1 << 20))
        rec.setdefault("repro", {})[cls] = cmd if len(cmd) < 2000 else cmd[:2000] + f"... (full: {dest}/cmd.sh)"


# ----------------------------------------------------------------------------------------

def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", default=str(ROOT / "target" / "release" / "aerostab"))
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--count", type=int, default=500)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=20.0)
    ap.add_argument("--out", help="work folder (default: a fresh temp folder, removed at the end)")
    ap.add_argument("--summary", help="write the JSON results here")
    ap.add_argument("--quick", action="store_true", help="CI preset: --count 400 --seed 10 --timeout 20")
    ap.add_argument("--mem-gib", type=float, default=6.0, help="RLIMIT_AS per run")
    ap.add_argument("--max-msg", type=int, default=2000, help="stderr longer than this is long-msg")
    ap.add_argument("--keep", action="store_true", help="keep the temp work folder")
    ap.add_argument("--list", action="store_true", help="print the generated commands and exit")
    cfg = ap.parse_args(argv)
    if cfg.quick:
        cfg.count, cfg.seed, cfg.timeout = 400, 10, 20.0
    cfg.bin = str(Path(cfg.bin).resolve())
    if not cfg.list and not os.access(cfg.bin, os.X_OK):
        print(f"--bin {cfg.bin}: not an executable file", file=sys.stderr)
        return 2
    if cfg.jobs < 1 or cfg.count < 0 or cfg.timeout <= 0:
        print("--jobs must be >= 1, --count >= 0, --timeout > 0", file=sys.stderr)
        return 2
    cfg.mem = int(cfg.mem_gib * (1 << 30))
    cfg.fsize = 1 << 30

    cases = shipped_cases()
    rng = random.Random(cfg.seed)
    inputs = [generate(i, rng, cases) for i in range(cfg.count)]
    if cfg.list:
        for inp in inputs:
            line = f"{inp.idx} {shlex.join(inp.args)[:300]} | {inp.desc[:200]}\n"
            sys.stdout.buffer.write(line.encode("utf-8", "backslashreplace"))
        return 0

    temp_owned = cfg.out is None
    cfg.work = Path(tempfile.mkdtemp(prefix="aerostab-attack-")) if temp_owned else Path(cfg.out).resolve()
    cfg.work.mkdir(parents=True, exist_ok=True)
    cfg.runs = cfg.work / "runs"
    cfg.repro = cfg.work / "repro"
    if cfg.runs.exists():
        force_rmtree(cfg.runs)
    if cfg.repro.exists():
        shutil.rmtree(cfg.repro)
    if (cfg.work / "reference").exists():
        shutil.rmtree(cfg.work / "reference")
    cfg.runs.mkdir()
    cfg.repro.mkdir()
    cfg.repro_count = {}
    t0 = time.monotonic()
    cfg.reference = build_reference(cfg)
    results: list[dict | None] = [None] * len(inputs)
    lock = threading.Lock()
    done = [0]

    def task(inp):
        rec = run_one(inp, cfg)
        with lock:
            done[0] += 1
            if rec["classes"] and any(k in FAILING for k in rec["classes"]):
                print(f"[{done[0]}/{len(inputs)}] #{inp.idx} {','.join(rec['classes'])} exit {rec['exit']}: "
                      f"{shlex.join(inp.args)[:160]}", file=sys.stderr)
            elif done[0] % 200 == 0:
                print(f"[{done[0]}/{len(inputs)}] {time.monotonic() - t0:.0f} s", file=sys.stderr)
        return rec

    # Repro slots are taken in completion order; with --jobs 1 that is input order.
    with concurrent.futures.ThreadPoolExecutor(max_workers=cfg.jobs) as ex:
        futs = {ex.submit(task, inp): inp.idx for inp in inputs}
        for f in concurrent.futures.as_completed(futs):
            results[futs[f]] = f.result()
    elapsed = time.monotonic() - t0
    force_rmtree(cfg.runs)

    hist: dict[str, int] = {}
    counts = {c: 0 for c in CLASSES}
    repros = {c: [] for c in CLASSES}
    for r in results:
        if r["exit"] is None:
            hist["not run"] = hist.get("not run", 0) + 1
            continue
        hist[str(r["exit"])] = hist.get(str(r["exit"]), 0) + 1
        for c in r["classes"]:
            counts[c] += 1
            if c in r.get("repro", {}) and len(repros[c]) < 20:
                repros[c].append({"id": r["id"], "command": r["repro"][c], "desc": r["desc"],
                                  "exit": r["exit"], "signal": r["signal"], "notes": r["notes"],
                                  "stderr_head": r["stderr_head"][:300]})
    slow = sorted(results, key=lambda r: -r["wall_s"])[:10]
    summary = {
        "binary": cfg.bin, "seed": cfg.seed, "inputs": len(results), "elapsed_s": round(elapsed, 1),
        "timeout_s": cfg.timeout, "exit_codes": dict(sorted(hist.items())), "classes": counts,
        "kinds": {k: sum(1 for r in results if r["kind"] == k) for k in ("file", "bytes", "set", "args", "special")},
        "commands": {c: sum(1 for r in results if r["args"] and r["args"][0] == c)
                     for c in ("analyze", "sweep", "compare", "check", "simulate", "converge", "scan", "bench")},
        "wall_s_median": sorted(r["wall_s"] for r in results)[len(results) // 2] if results else 0,
        "slowest": [{"id": r["id"], "wall_s": r["wall_s"], "args": shlex.join(r["args"])[:200]} for r in slow],
        "reproducers": {c: v for c, v in repros.items() if v},
        "repro_dir": str(cfg.repro) if not temp_owned or cfg.keep else None,
    }
    text = json.dumps(summary, indent=2, ensure_ascii=True)
    if cfg.summary:
        Path(cfg.summary).write_text(text + "\n")
    print(f"aerostab mutation campaign: seed {cfg.seed}, {len(results)} inputs, {elapsed:.1f} s")
    print("exit codes: " + ", ".join(f"{k}: {v}" for k, v in summary["exit_codes"].items()))
    print("classes:    " + ", ".join(f"{k}: {v}" for k, v in counts.items()))
    for c, v in summary["reproducers"].items():
        print(f"-- {c} ({counts[c]}), first reproducers:")
        for x in v[:5]:
            print(f"   #{x['id']} exit {x['exit']} {x['notes'][:2]}\n     {x['command'][:300]}")
    if temp_owned and not cfg.keep:
        shutil.rmtree(cfg.work, ignore_errors=True)
    elif summary["repro_dir"]:
        print(f"reproducers: {cfg.repro}")
    failed = sum(counts[c] for c in FAILING)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
