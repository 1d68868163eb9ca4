#!/usr/bin/python3
"""scripts/robustness_campaign.py (issue 16 item 3) on a campaign small enough for CI.

1. Bad campaign files: one line naming the file and the key, exit 2, nothing written.
2. A two-base, two-axis campaign of 8 runs: the document's counts equal an independent count
   of the parts' results.jsonl, the envelope row is marked, a second invocation reruns nothing.

usage: robustness_campaign_test.py ALPHRED SOURCE_DIR SCRATCH_DIR
"""
import json
import os
import shutil
import subprocess
import sys

alphred, source, scratch = sys.argv[1:4]
script = os.path.join(source, "scripts", "robustness_campaign.py")
shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def run(campaign, out, doc):
    return subprocess.run(["/usr/bin/python3", script, "--campaign", campaign, "--alphred", alphred, "--out", out,
                           "--doc", doc, "--jobs", "2"], capture_output=True, text=True, timeout=1200)


# 1. Bad input.
bad = {
    "unknown_key.yaml": ("bases: [{name: a, scenario: scenarios/stand.yaml}]\naxes: [{name: f, vary: [{key: ground.friction, values: [1]}]}]\nsurprise: 1\n", "surprise: unknown key"),
    "no_scenario.yaml": ("bases: [{name: a, scenario: scenarios/nope.yaml}]\naxes: [{name: f, vary: [{key: ground.friction, values: [1]}]}]\n", "bases[0].scenario: no scenario file"),
    "bad_skip.yaml": ("bases: [{name: a, scenario: scenarios/stand.yaml, skip: [g]}]\naxes: [{name: f, vary: [{key: ground.friction, values: [1]}]}]\n", "bases[0].skip: 'g' names no axis"),
    "bad_key.yaml": ("bases: [{name: a, scenario: scenarios/stand.yaml}]\naxes: [{name: f, vary: [{key: ground.frictoin, values: [1]}]}]\n", "names no scenario key"),
}
for name, (text, says) in bad.items():
    path = os.path.join(scratch, name)
    with open(path, "w") as f:
        f.write(text)
    out = os.path.join(scratch, "out_" + name)
    doc = os.path.join(scratch, "doc_" + name + ".md")
    r = run(path, out, doc)
    lines = [l for l in r.stderr.splitlines() if l.strip()]
    check(r.returncode == 2, f"{name}: exit 2 (got {r.returncode})")
    check(any(says in l for l in lines), f"{name}: says '{says}' ({r.stderr.strip()[:200]})")
    check(not os.path.exists(doc), f"{name}: no document written")
    check(not os.path.exists(out), f"{name}: nothing written")

# 2. A small campaign.
campaign = os.path.join(scratch, "small.yaml")
with open(campaign, "w") as f:
    f.write("""envelope: {friction: {min: 0.4}}
bases:
  - {name: stand, scenario: scenarios/stand.yaml, set: {duration_s: 1.0}}
  - {name: stand_short, scenario: scenarios/stand.yaml, set: {duration_s: 0.5}, skip: [strength]}
axes:
  - name: friction
    seeds: [1, 2]
    vary: [{key: ground.friction, values: [0.3, 0.8]}]
  - name: strength
    seeds: [1, 1]
    vary: [{key: actuator_strength, values: [0.85, 1.15]}]
""")
out = os.path.join(scratch, "small_out")
doc = os.path.join(scratch, "small.md")
r = run(campaign, out, doc)
check(r.returncode == 0, f"small campaign: exit 0 (got {r.returncode}: {r.stderr[-400:]})")
parts = sorted(os.listdir(os.path.join(out, "parts"))) if os.path.isdir(os.path.join(out, "parts")) else []
check(parts == ["stand__friction", "stand__strength", "stand_short__friction"], f"parts {parts}")
held = total = 0
for p in parts:
    with open(os.path.join(out, "parts", p, "results.jsonl")) as f:
        rows = [json.loads(l) for l in f if l.strip()]
    total += len(rows)
    held += sum(1 for row in rows if row["hold"])
check(total == 10, f"10 runs (got {total})")
text = open(doc).read() if os.path.exists(doc) else ""
check(f"**Runs**: {total}; {held} held" in text, "the document's run count equals results.jsonl's")
check("| 0.8 (envelope) |" in text and "| 0.3 |" in text, "friction 0.8 is inside the envelope, 0.3 outside")
check("![hold rate against friction](robustness/friction.png)" in text, "the friction plot is linked")
check(os.path.exists(os.path.join(scratch, "robustness", "friction.png")), "the friction plot exists")
r2 = run(campaign, out, doc)
check(r2.returncode == 0 and r2.stdout.count("held") >= 3, "the rerun succeeds")
logs = [open(os.path.join(out, "sweeps", p + ".log")).read() for p in parts]
check(all("0 to run" in l or "nothing to run" in l or "already" in l for l in logs), "the rerun ran nothing again: " + logs[0][-300:])

print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
