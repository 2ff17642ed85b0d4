#!/usr/bin/env python3
"""A study cut into shards (bench mission --shard K/N, one with --jobs 2) and merged with
bench merge gives the same table as one run over the same seeds: the same worlds, in seed
order, with the same outcomes, reasons and simulated times; only the timing differs. Bad
parts are refused in one line naming the file.

usage: study_shards_test.py AIRGROUND SCRATCH_DIR
"""
import json
import os
import shutil
import subprocess
import sys

airground, scratch = sys.argv[1], sys.argv[2]
shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)
STUDY = ["bench", "mission", "--worlds", "3", "--first-seed", "21"]


def run(args, expect_rc=None, timeout=900):
    p = subprocess.run([airground] + args, capture_output=True, text=True, timeout=timeout)
    if expect_rc is not None and p.returncode != expect_rc:
        sys.exit(f"FAIL: {' '.join(args)} exited {p.returncode}, not {expect_rc}:\n{p.stdout}\n{p.stderr}")
    return p


def save(name, text):
    path = os.path.join(scratch, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def table(text):
    """The table without its timing line."""
    return [line for line in text.splitlines() if " s simulated in " not in line]


one = json.loads(run(STUDY + ["--json"]).stdout)
part1 = save("part_1.json", run(STUDY + ["--shard", "1/2", "--json"]).stdout)
part2 = save("part_2.json", run(STUDY + ["--shard", "2/2", "--jobs", "2", "--json"]).stdout)
p1, p2 = json.load(open(part1)), json.load(open(part2))
assert [r["seed"] for r in p1["runs"]] == [21], p1["runs"]
assert [r["seed"] for r in p2["runs"]] == [22, 23], p2["runs"]
assert p2["jobs"] == 2

merged = json.loads(run(["bench", "merge", part2, part1, "--json"]).stdout)  # any order
strip = lambda runs: [{k: r[k] for k in ("seed", "success", "reason", "simulated_s")} for r in runs]
assert strip(merged["runs"]) == strip(one["runs"]), (merged["runs"], one["runs"])
for key in ("worlds", "first_seed", "planner", "allocator", "detector", "bus", "succeeded", "success_rate", "failures"):
    assert merged[key] == one[key], (key, merged[key], one[key])
assert merged["shard"] == {"index": 1, "count": 1}

# The printed table: the merge's is the one run's, line for line but the time.
one_text = run(STUDY).stdout
merged_text = run(["bench", "merge", part1, part2]).stdout
one_table = [l for l in table(one_text) if not l.startswith("world ")]
assert table(merged_text) == one_table, (merged_text, one_text)

# Bad parts: one line naming the file (or the missing shard), exit 2.
def refused(args, expect):
    p = run(args, expect_rc=2)
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and expect in lines[0], (args, p.stderr)


refused(["bench", "merge", part1], "airground bench merge: shard 2/2 is missing (seeds 22..23)")
refused(["bench", "merge", part1, part1], f"airground bench merge: {part1}: shard 1/2 again (also in {part1})")
other = dict(p2, planner="dwa")
refused(["bench", "merge", part1, save("other.json", json.dumps(other))],
        "another study than " + part1 + " (planner dwa, not gd-dwa)")
refused(["bench", "merge", save("bad.json", "{\"bench\": ")], "bad.json: not a JSON object")
refused(["bench", "merge", os.path.join(scratch, "absent.json")], "absent.json: no such file")
refused(["bench", "merge", scratch], f"{scratch}: is a folder, not a file")
print("ok")
