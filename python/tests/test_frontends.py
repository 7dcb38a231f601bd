"""The Python functions and the command line name every shared option alike, with the same
default: both come from the library's settings, and this test reads the command line's own
reference (docs/cli.md, generated from the binary and checked by its test) to compare."""

import inspect
import math
import pathlib
import re

import spdeshape as sd

CLI_MD = pathlib.Path(__file__).resolve().parents[2] / "docs" / "cli.md"

# Python function -> command. A Python parameter is compared with the option of the same
# name (`_` for `-`), or the one named here.
PAIRS = {
    "cohort_classify": "cohort classify",
    "cohort_features": "cohort features",
    "cohort_stats": "cohort stats",
    "cohort_manifest": "cohort manifest",
    "cohort_run": "cohort run",
    "shapes_run": "shapes run",
    "shapes_classify": "shapes classify",
    "simulate_cohort": "simulate cohort",
    "subject": "subject",
    "gm_mesh": "gm-mesh",
    "landmarks": "landmarks",
    "thickness": "thickness",
    "thfs": "thfs",
    "geodesic": "geodesic",
    "render": "render",
    "eigenpairs": "spectrum",
    "ac_curves": "ac",
    "gp_cross_validate": "gp cv",
    "gp_train": "gp train",
    "gp_predict": "gp predict",
}
RENAMED = {"classifiers": "classifier"}


def commands():
    """Each command's options: name -> (default or None, possible values)."""
    out = {}
    cmd = None
    opt = None
    for line in CLI_MD.read_text().splitlines():
        m = re.match(r"^## `spdeshape (.+)`$", line)
        if m:
            cmd = m.group(1)
            out[cmd] = {}
            opt = None
            continue
        if cmd is None:
            continue
        if line.startswith("* `"):
            m = re.search(r"`--([a-z0-9-]+)", line)
            opt = m.group(1) if m else None
            if opt:
                out[cmd][opt] = [None, []]
            continue
        m = re.match(r"^  Default values?: (.*)$", line)
        if m and opt:
            out[cmd][opt][0] = ",".join(re.findall(r"`([^`]*)`", m.group(1)))
            continue
        m = re.match(r"^  - `([^`]+)`", line)
        if m and opt:
            out[cmd][opt][1].append(m.group(1))
    return out


def same(py, cli):
    if isinstance(py, bool):
        return cli is None and not py or str(cli).lower() == str(py).lower()
    if isinstance(py, (list, tuple)):
        if not py:
            return cli is None
        if cli is None:
            return False
        # A pair of numbers is written `A,B` or `AxB` on the command line.
        parts = re.split(r"[,x]", cli)
        return len(parts) == len(py) and all(same(a, b) for a, b in zip(py, parts))
    if isinstance(py, (int, float)):
        try:
            return cli is not None and math.isclose(float(cli), float(py), rel_tol=1e-12)
        except ValueError:
            return False
    return str(py) == cli


def test_shared_options_have_one_spelling_and_one_default():
    cli = commands()
    checked, problems = 0, []
    for fname, cmd in PAIRS.items():
        assert cmd in cli, f"docs/cli.md has no `spdeshape {cmd}`"
        fn = getattr(sd, fname)
        for name, p in inspect.signature(fn).parameters.items():
            opt = RENAMED.get(name, name.replace("_", "-"))
            if opt not in cli[cmd] or p.default is inspect.Parameter.empty:
                continue
            default, values = cli[cmd][opt]
            checked += 1
            given = list(p.default) if isinstance(p.default, (list, tuple)) else [p.default]
            if values:
                for v in given:
                    if isinstance(v, str) and v not in values:
                        problems.append(f"{fname}({name}={v!r}): `spdeshape {cmd} --{opt}` takes {values}")
            # None in Python means "the library's default", which the command line shows.
            if p.default is not None and not same(p.default, default):
                problems.append(
                    f"{fname}({name}={p.default!r}) but `spdeshape {cmd} --{opt}` defaults to {default!r}"
                )
    assert checked > 40, checked
    assert not problems, "\n".join(problems)
