#!/usr/bin/python3
"""The robustness campaign (issue 16 item 3): runs sweeps/robustness.yaml and writes
docs/robustness.md with its tables and plots.

    /usr/bin/python3 scripts/robustness_campaign.py [--jobs N] [--campaign FILE] [--out DIR]
                                                    [--doc FILE] [--only BASE__AXIS ...] [--dry-run]

Every (base, axis) part is an ordinary `alphred sweep` (docs/sweeps.md) of a base scenario
written under OUT/scenarios/, so a part can be rerun or inspected alone, and a campaign that
was stopped resumes where it stopped (finished runs are not rerun). Bad campaign files get one
line naming the file, the key and the problem, exit 2, and nothing is written.
"""
import argparse
import copy
import json
import math
import os
import shutil
import subprocess
import sys
import time

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

CAMPAIGN_KEYS = {"out", "envelope", "bases", "axes"}
BASE_KEYS = {"name", "scenario", "set", "skip"}
AXIS_KEYS = {"name", "seeds", "vary", "seed_keys", "base_set"}
ENVELOPE_KEYS = {"push": {"max_speed_mps"}, "friction": {"min"}, "blocks": {"max_height_m"}}


class CampaignError(Exception):
    pass


def fail(path, key, problem):
    raise CampaignError(f"{path}: {key}: {problem}" if key else f"{path}: {problem}")


def only_keys(path, where, mapping, allowed):
    if not isinstance(mapping, dict):
        fail(path, where, "expected a mapping")
    for k in mapping:
        if k not in allowed:
            fail(path, f"{where}.{k}" if where else k, "unknown key")


def plain_name(path, key, name):
    if not isinstance(name, str) or not name or any(c in name for c in "/\\ \t\n") or "__" in name:
        fail(path, key, f"expected a plain name without '/', spaces or '__', got {name!r}")


def load_campaign(path):
    if not os.path.isfile(path):
        fail(path, "", "no such file")
    try:
        with open(path) as f:
            c = yaml.safe_load(f)
    except yaml.YAMLError as e:
        fail(path, "", f"not YAML: {str(e).splitlines()[0]}")
    only_keys(path, "", c, CAMPAIGN_KEYS)
    for k in ("bases", "axes"):
        if not isinstance(c.get(k), list) or not c[k]:
            fail(path, k, "expected a non-empty list")
    axes = {}
    for i, a in enumerate(c["axes"]):
        where = f"axes[{i}]"
        only_keys(path, where, a, AXIS_KEYS)
        plain_name(path, where + ".name", a.get("name"))
        if a["name"] in axes:
            fail(path, where + ".name", f"'{a['name']}' is named twice")
        if not isinstance(a.get("vary"), list) or not a["vary"]:
            fail(path, where + ".vary", "expected a non-empty list (docs/sweeps.md)")
        axes[a["name"]] = a
    names = set()
    for i, b in enumerate(c["bases"]):
        where = f"bases[{i}]"
        only_keys(path, where, b, BASE_KEYS)
        plain_name(path, where + ".name", b.get("name"))
        if b["name"] in names:
            fail(path, where + ".name", f"'{b['name']}' is named twice")
        names.add(b["name"])
        scenario = os.path.join(ROOT, b.get("scenario", ""))
        if not b.get("scenario") or not os.path.isfile(scenario):
            fail(path, where + ".scenario", f"no scenario file {b.get('scenario')!r} in the checkout")
        for s in b.get("skip", []):
            if s not in axes:
                fail(path, where + ".skip", f"'{s}' names no axis")
        if "set" in b and not isinstance(b["set"], dict):
            fail(path, where + ".set", "expected a mapping of top-level scenario keys")
    env = c.get("envelope", {})
    only_keys(path, "envelope", env, set(ENVELOPE_KEYS))
    for k, v in env.items():
        only_keys(path, f"envelope.{k}", v, ENVELOPE_KEYS[k])
    return c


def part_name(base, axis):
    return f"{base['name']}__{axis['name']}"


def write_part(campaign, base, axis, out):
    """Writes the part's base scenario and sweep file; returns the sweep file's path."""
    with open(os.path.join(ROOT, base["scenario"])) as f:
        scenario = yaml.safe_load(f)
    scenario.update(copy.deepcopy(base.get("set", {})))
    scenario.update(copy.deepcopy(axis.get("base_set", {})))
    name = part_name(base, axis)
    scenario["name"] = name
    # The robot by its folder, so the scenario loads wherever OUT is.
    scenario["robot"] = os.path.join(ROOT, "robots", scenario.get("robot", "alphred2"))
    os.makedirs(os.path.join(out, "scenarios"), exist_ok=True)
    os.makedirs(os.path.join(out, "sweeps"), exist_ok=True)
    scenario_path = os.path.join(out, "scenarios", name + ".yaml")
    sweep_path = os.path.join(out, "sweeps", name + ".yaml")
    sweep = {"scenario": scenario_path, "vary": axis["vary"], "out": os.path.join(out, "parts", name)}
    if "seeds" in axis:
        sweep["seeds"] = axis["seeds"]
    if "seed_keys" in axis:
        sweep["seed_keys"] = axis["seed_keys"]
    for p, doc in ((scenario_path, scenario), (sweep_path, sweep)):
        tmp = p + ".tmp"
        with open(tmp, "w") as f:
            f.write(f"# Written by scripts/robustness_campaign.py from {campaign}; do not edit.\n")
            yaml.safe_dump(doc, f, sort_keys=False, default_flow_style=None)
        os.replace(tmp, p)
    return sweep_path


def parts(campaign):
    axes = {a["name"]: a for a in campaign["axes"]}
    for b in campaign["bases"]:
        for a in campaign["axes"]:
            if a["name"] not in b.get("skip", []):
                yield b, axes[a["name"]]


def read_results(part_dir):
    rows = []
    path = os.path.join(part_dir, "results.jsonl")
    if not os.path.isfile(path):
        return rows
    with open(path) as f:
        for line in f:
            if line.strip():
                rows.append(json.loads(line))
    return rows


# --- the axis value each run is tabulated by ---------------------------------------------

def axis_label(axis, values):
    """(sort key, label) of a run's value on its axis."""
    name = axis["name"]
    if name == "push":
        dv = values["disturbances[0].delta_v"]
        speed = round(math.hypot(dv[0], dv[1]), 3)
        return speed, f"{speed:g} m/s"
    if name == "blocks":
        h = values["terrain[0].height"]
        return h[1], f"{h[0] * 100:g}-{h[1] * 100:g} cm"
    (key, v), = values.items()
    return float(v), f"{v:g}"


def in_envelope(axis, sort_key, env):
    name = axis["name"]
    if name == "push" and "push" in env:
        return sort_key <= env["push"]["max_speed_mps"] + 1e-9
    if name == "friction" and "friction" in env:
        return sort_key >= env["friction"]["min"] - 1e-9
    if name == "blocks" and "blocks" in env:
        return sort_key <= env["blocks"]["max_height_m"] + 1e-9
    return False


def push_direction(values):
    dv = values["disturbances[0].delta_v"]
    return int(round(math.degrees(math.atan2(dv[1], dv[0])))) % 360


def wilson(held, n):
    if n == 0:
        return (float("nan"), float("nan"))
    z = 1.959963984540054
    p = held / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


def cell(held, n):
    if n == 0:
        return "-"
    return f"{held}/{n}" if held == n else f"**{held}/{n}**"


def plot_axis(axis_name, series, png):
    """Hold rate against the axis value, one line per base (gnuplot, as `alphred sweep`)."""
    if shutil.which("gnuplot") is None:
        return False
    dat = png[:-4] + ".dat"
    with open(dat, "w") as f:
        for base, points in series.items():
            f.write(f'"{base}"\n')
            for x, held, n in points:
                f.write(f"{x} {100.0 * held / n}\n")
            f.write("\n\n")
    n_series = len(series)
    script = (
        "set terminal pngcairo size 900,500\n" f"set output '{png}'\n"
        f"set title 'Hold rate against {axis_name}'\n" "set ylabel 'hold rate, %'\n"
        f"set xlabel '{axis_name}'\n" "set yrange [0:105]\n" "set key outside right\n" "set grid\n"
        f"plot for [i=0:{n_series - 1}] '{dat}' index i using 1:2 with linespoints title columnheader(1)\n")
    ok = subprocess.run(["gnuplot"], input=script, text=True, capture_output=True).returncode == 0
    os.remove(dat)
    return ok


def write_doc(campaign, campaign_path, out, doc):
    timing_path = os.path.join(out, "timing.json")
    timing = json.load(open(timing_path)) if os.path.isfile(timing_path) else {}
    elapsed_s = sum(t["elapsed_s"] for t in timing.values())
    jobs = sorted({t["jobs"] for t in timing.values()}) or ["?"]
    loads = [t["load_after"] for t in timing.values() if t.get("load_after") is not None] or [float("nan")]
    commits = {}
    for t in timing.values():
        if t.get("commit"):
            commits[t["commit"]] = commits.get(t["commit"], 0) + 1
    env = campaign.get("envelope", {})
    figdir = os.path.join(os.path.dirname(doc), "robustness")
    os.makedirs(figdir, exist_ok=True)
    lines = []
    total = [0, 0]
    envelope_total = [0, 0]
    weakest = []
    per_axis = {}
    for base, axis in parts(campaign):
        rows = read_results(os.path.join(out, "parts", part_name(base, axis)))
        per_axis.setdefault(axis["name"], {})[base["name"]] = rows
    bases = [b["name"] for b in campaign["bases"]]
    body = []
    for axis in campaign["axes"]:
        runs_by_base = per_axis.get(axis["name"], {})
        cells = {}   # sort key -> label, {base: [held, n]}
        for b, rows in runs_by_base.items():
            for r in rows:
                key, label = axis_label(axis, r["values"])
                entry = cells.setdefault(key, [label, {}])
                c = entry[1].setdefault(b, [0, 0])
                c[0] += 1 if r["hold"] else 0
                c[1] += 1
        cols = [b for b in bases if b in runs_by_base]
        body.append(f"### {axis['name']}\n")
        body.append("| value | " + " | ".join(cols) + " | all |")
        body.append("| --- |" + " --- |" * (len(cols) + 1))
        series = {b: [] for b in cols}
        for key in sorted(cells):
            label, by_base = cells[key]
            held = sum(c[0] for c in by_base.values())
            n = sum(c[1] for c in by_base.values())
            total[0] += held
            total[1] += n
            inside = in_envelope(axis, key, env)
            if inside:
                envelope_total[0] += held
                envelope_total[1] += n
            row = [cell(*by_base.get(b, [0, 0])) for b in cols]
            body.append(f"| {label}{' (envelope)' if inside else ''} | " + " | ".join(row) + f" | {cell(held, n)} |")
            for b in cols:
                if b in by_base:
                    h, m = by_base[b]
                    series[b].append((key, h, m))
                    weakest.append((h / m, m, axis["name"], label, b, h))
        if axis["name"] == "push":
            # Which way the pushes that fell went (all strengths, all bases).
            by_dir = {}
            for b, rows in runs_by_base.items():
                for r in rows:
                    d = by_dir.setdefault(push_direction(r["values"]), [0, 0])
                    d[0] += 1 if r["hold"] else 0
                    d[1] += 1
            body.append("")
            body.append("By direction (world frame, 0° = forward, 90° = left; every strength and base): " +
                        ", ".join(f"{d}° {cell(*by_dir[d])}" for d in sorted(by_dir)) + ".")
        png = os.path.join(figdir, f"{axis['name']}.png")
        if plot_axis(axis["name"], series, png):
            body.append(f"\n![hold rate against {axis['name']}](robustness/{axis['name']}.png)")
        body.append("")
    weakest.sort()
    lo, hi = wilson(*total)
    elo, ehi = wilson(*envelope_total)
    rate = 100.0 * total[0] / total[1] if total[1] else float("nan")
    erate = 100.0 * envelope_total[0] / envelope_total[1] if envelope_total[1] else float("nan")
    lines += [
        "# Robustness: what the stack survives",
        "",
        "Written by `scripts/robustness_campaign.py` from `" + os.path.relpath(campaign_path, ROOT) +
        "`; do not edit by hand. Regenerate with",
        "",
        "```sh",
        f"/usr/bin/python3 scripts/robustness_campaign.py --jobs {jobs[-1]}",
        "```",
        "",
        "Each base scenario (the MPC and PD trots at 0.4 and 1.0 m/s and the two planner scenarios, every one on the EKF) "
        "runs against each perturbation axis, one axis at a time. A run **holds** when it ends without a fall "
        "(summary.json `fell`, DESIGN.md) and exits 0. A cell reads held/runs, in bold where a run fell. Each part is an "
        "`alphred sweep` (docs/sweeps.md) whose files are under `" + os.path.relpath(out, ROOT) + "/parts/`.",
        "",
        f"- **Runs**: {total[1]}; {total[0]} held: **{rate:.1f} %** (95 % Wilson interval {100 * lo:.1f}-{100 * hi:.1f} %). "
        f"Goal: ≥ 95 % over the whole table — {'met' if rate >= 95.0 else 'not met'}.",
        f"- **Inside D's envelope** (pushes ≤ {env.get('push', {}).get('max_speed_mps', '-')} m/s, friction ≥ "
        f"{env.get('friction', {}).get('min', '-')}, blocks ≤ {100 * env.get('blocks', {}).get('max_height_m', 0):g} cm): "
        f"{envelope_total[0]}/{envelope_total[1]} = **{erate:.1f} %** (interval {100 * elo:.1f}-{100 * ehi:.1f} %). "
        f"Goal: 100 % — {'met' if envelope_total[0] == envelope_total[1] else 'not met'}.",
        f"- **Wall time**: {elapsed_s / 60:.1f} min, the sum of the parts' times (`OUT/timing.json`), with "
        f"`--jobs {', '.join(map(str, jobs))}` on this machine (2 cores); "
        + (f"the load average after the parts was {min(loads):.1f}-{max(loads):.1f} where recorded (above ~2, other "
           "work shared the machine). " if loads[0] == loads[0] else "the load was not recorded. ") +
        "Hold results do not depend on the load: every run is deterministic for its seed.",
        "- **Commits** the parts ran on (the checkout's HEAD when each part ran; `OUT/timing.json`): " +
        (", ".join(f"`{c}` ({n} parts)" for c, n in sorted(commits.items())) if commits else "not recorded") + ".",
        "",
        "## The weakest cells",
        "",
        "The next things to fix, lowest hold rate first:",
        "",
    ]
    for r, n, axis, label, base, h in [w for w in weakest if w[0] < 1.0][:8]:
        lines.append(f"- {base}, {axis} {label}: {h}/{n}")
    if not any(w[0] < 1.0 for w in weakest):
        lines.append("- none: every cell held every run")
    lines += ["", "## Tables", ""] + body
    lines += [
        "## What each axis is",
        "",
        "| axis | keys (docs/scenarios.md) | values | seeds |",
        "| --- | --- | --- | --- |",
    ]
    for a in campaign["axes"]:
        keys = ", ".join(f"`{v['key']}`" for v in a["vary"])
        vals = "; ".join(
            (f"{len(v['values'])} values" if "values" in v else
             f"range {v['range']} in {v['steps']} steps" if "range" in v else
             f"{v['draws']} draws in {v['random']}") for v in a["vary"])
        seeds = a.get("seeds", ["base", "base"])
        lines.append(f"| {a['name']} | {keys} | {vals} | {seeds[0]}-{seeds[1]} |")
    lines.append("")
    tmp = doc + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(lines))
    os.replace(tmp, doc)


def record_part_time(out, name, elapsed_s, jobs, log):
    """OUT/timing.json: each part's last wall time, its --jobs and the load around it; a part
    that ran nothing new (all complete) keeps its earlier entry."""
    with open(log) as f:
        if " 0 to run" in f.read():
            return
    path = os.path.join(out, "timing.json")
    timing = json.load(open(path)) if os.path.isfile(path) else {}
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    timing[name] = {"elapsed_s": round(elapsed_s, 1), "jobs": jobs, "load_after": round(os.getloadavg()[0], 1),
                    "commit": commit or None}
    with open(path + ".tmp", "w") as f:
        json.dump(timing, f, indent=1, sort_keys=True)
    os.replace(path + ".tmp", path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--campaign", default=os.path.join(ROOT, "sweeps", "robustness.yaml"))
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--alphred", default=os.path.join(ROOT, "build", "alphred"))
    ap.add_argument("--out", default=None, help="default: the campaign's out:, from the checkout")
    ap.add_argument("--doc", default=os.path.join(ROOT, "docs", "robustness.md"))
    ap.add_argument("--only", nargs="*", default=None, help="run only these BASE__AXIS parts")
    ap.add_argument("--dry-run", action="store_true", help="print the parts and their run counts")
    ap.add_argument("--doc-only", action="store_true", help="rewrite the document from the results in OUT; run nothing")
    args = ap.parse_args()
    try:
        campaign = load_campaign(args.campaign)
        if args.jobs < 1:
            fail(args.campaign, "", f"--jobs must be at least 1, got {args.jobs}")
        if not os.access(args.alphred, os.X_OK):
            fail(args.alphred, "", "no alphred binary (build it first: see the README)")
        names = [part_name(b, a) for b, a in parts(campaign)]
        for o in args.only or []:
            if o not in names:
                fail(args.campaign, "", f"--only {o}: no such part (parts: {', '.join(names)})")
    except CampaignError as e:
        print(f"robustness_campaign: {e}", file=sys.stderr)
        return 2
    out = os.path.abspath(args.out or os.path.join(ROOT, campaign.get("out", "out/robustness")))
    todo = [(b, a) for b, a in parts(campaign) if args.only is None or part_name(b, a) in args.only]
    # Every part is checked by the sweep's own --dry-run (which loads every generated
    # scenario) before anything is run or written under OUT.
    import tempfile
    with tempfile.TemporaryDirectory(prefix="campaign_check_") as check_dir:
        for b, a in todo:
            sweep = write_part(args.campaign, b, a, check_dir)
            r = subprocess.run([args.alphred, "sweep", sweep, "--dry-run"], capture_output=True, text=True)
            if r.returncode != 0:
                msg = (r.stderr.strip() or r.stdout.strip()).splitlines()
                print(f"robustness_campaign: {args.campaign}: part {part_name(b, a)}: "
                      f"{msg[-1] if msg else 'exit ' + str(r.returncode)}", file=sys.stderr)
                return 2
    if args.doc_only:
        todo = []
    load_before = os.getloadavg()[0]
    for i, (b, a) in enumerate(todo):
        sweep = write_part(args.campaign, b, a, out)
        cmd = [args.alphred, "sweep", sweep, "--jobs", str(args.jobs)] + (["--dry-run"] if args.dry_run else [])
        log = os.path.join(out, "sweeps", part_name(b, a) + ".log")
        t0 = time.monotonic()
        with open(log, "w") as f:
            rc = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT).returncode
        rows = read_results(os.path.join(out, "parts", part_name(b, a)))
        held = sum(1 for r in rows if r["hold"])
        if rc == 0 and not args.dry_run:
            record_part_time(out, part_name(b, a), time.monotonic() - t0, args.jobs, log)
        print(f"[{i + 1}/{len(todo)}] {part_name(b, a)}: exit {rc}, {held}/{len(rows)} held, "
              f"{time.monotonic() - t0:.0f} s (log {os.path.relpath(log, ROOT)})", flush=True)
        if rc == 2:   # checked above; the checkout changed under the campaign
            with open(log) as f:
                print(f.read(), file=sys.stderr)
            return 2
    if args.dry_run:
        return 0
    write_doc(campaign, args.campaign, out, args.doc)
    print(f"wrote {os.path.relpath(args.doc, ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
