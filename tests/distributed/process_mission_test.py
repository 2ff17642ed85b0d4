#!/usr/bin/env python3
"""The mission as one process per node (`airground mission --processes`) on loopback.

Runs the in-process twin on the default world for reference, then the same world with
--processes at --rate R on a DDS domain of its own, and checks: success, every marker
found and every target reached, no collision, the estimate error within 2x of the
in-process run's, and that each node ran as a process of its own (seen in /proc while the
mission ran). With --listener, a ROS 2 subscriber built only from ROS 2's message
definitions (tests/dds) reads cmd_vel, scan and clock from the running processes.

Bounded in time; every process it starts is killed on the way out.
"""
import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time


def node_roles_running(parent_pid):
    """The `airground node ROLE [--name N]` children of parent_pid, from /proc."""
    seen = set()
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/stat") as f:
                ppid = int(f.read().rsplit(")", 1)[1].split()[1])
            if ppid != parent_pid:
                continue
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                argv = f.read().split(b"\0")
        except (OSError, ValueError, IndexError):
            continue
        argv = [a.decode() for a in argv if a]
        if len(argv) >= 3 and argv[1] == "node":
            name = argv[argv.index("--name") + 1] if "--name" in argv else argv[2]
            seen.add(name)
    return seen


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--airground", required=True)
    ap.add_argument("--domain", type=int, required=True)
    ap.add_argument("--rate", default="4")
    ap.add_argument("--listener")
    ap.add_argument("--timeout", type=float, default=600)
    ap.add_argument("--fault", action="append", default=[], help="passed on: NODE:kill@T, ...")
    ap.add_argument("--dds-config", help="passed on (e.g. Cyclone's XmitLossiness)")
    ap.add_argument("--max-wall", help="passed on: the mission's wall-clock limit (s)")
    ap.add_argument("--lost", help="ROBOT@T: robot killed at T; its loss must be acted on within 3 s wall")
    ap.add_argument("--expect-outcome", default="all_targets_reached",
                    help="the mission's outcome; anything but all_targets_reached is a failed mission (exit 1)")
    args = ap.parse_args()

    work = tempfile.mkdtemp(prefix="airground-processes-")
    reference = os.path.join(work, "in_process")
    subprocess.run([args.airground, "mission", "--quiet", "--out", reference], check=False,
                   stdout=subprocess.DEVNULL, timeout=args.timeout)
    with open(os.path.join(reference, "summary.json")) as f:
        ref = json.load(f)

    out = os.path.join(work, "processes")
    command = [args.airground, "mission", "--processes", "--quiet", "--rate", args.rate,
               "--domain", str(args.domain), "--out", out]
    for f in args.fault:
        command += ["--fault", f]
    if args.dds_config:
        command += ["--dds-config", args.dds_config]
    if args.max_wall:
        command += ["--max-wall", args.max_wall]
    mission = subprocess.Popen(command, start_new_session=True)
    listener = None
    if args.listener:
        listener = subprocess.Popen([args.listener, "--domain", str(args.domain), "--seconds", "25",
                                     "--robot", "ugv0"], stdout=subprocess.PIPE, text=True, start_new_session=True)
    seen = set()
    failures = []
    try:
        start = time.monotonic()
        while mission.poll() is None:
            if time.monotonic() - start > args.timeout:
                failures.append(f"the mission did not end within {args.timeout:.0f} s")
                break
            seen |= node_roles_running(mission.pid)
            time.sleep(0.2)
        rc = mission.wait(timeout=30)
        expected_rc = 0 if args.expect_outcome == "all_targets_reached" else 1
        if rc != expected_rc:
            failures.append(f"airground mission --processes exited with {rc}, expected {expected_rc}")
        if listener:
            text, _ = listener.communicate(timeout=60)
            print("listener:", text.strip())
            if listener.returncode != 0:
                failures.append(f"the ROS 2 listener failed: {text.strip()}")
    finally:
        for p in (mission, listener):
            if p and p.poll() is None:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()

    expected = {"sim", "uav", "coordinator", "gcs", "ugv0", "ugv1"}
    if args.expect_outcome != "all_targets_reached":
        seen |= {"uav"}  # may die before the first look
    if seen != expected:
        failures.append(f"node processes seen: {sorted(seen)}, expected {sorted(expected)}")
    try:
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
    except OSError as e:
        failures.append(f"no summary.json: {e}")
        s = None
    if s and args.expect_outcome != "all_targets_reached":
        print(f"processes: outcome {s['outcome']} ({s['end_reason']}), {s['timing']['wall_s']} s wall")
        if s["outcome"] != args.expect_outcome:
            failures.append(f"outcome {s['outcome']}, expected {args.expect_outcome}")
        s = None  # nothing else to hold a failed mission to
    if s:
        m = s["markers"]
        print(f"processes: success {s['success']} ({s['end_reason']}), detected {m['detected']}/{m['total']}, "
              f"reached {m['reached']}, collisions {s['collisions']['count']}, "
              f"error {s['estimate_error_mm']['mean']} mm (in-process {ref['estimate_error_mm']['mean']} mm), "
              f"bus {s['bus']} rate {s.get('rate')}, {s['timing']['wall_s']} s wall")
        if not s["success"]:
            failures.append("the mission did not succeed: " + s["end_reason"])
        if m["detected"] != m["total"] or m["reached"] != m["total"]:
            failures.append(f"detected {m['detected']}, reached {m['reached']} of {m['total']}")
        if s["collisions"]["count"] != 0:
            failures.append(f"{s['collisions']['count']} collisions")
        if s["bus"] != "dds":
            failures.append(f"summary bus '{s['bus']}'")
        # The plain run's figure (issue 13); a fault run must succeed, its error is stated.
        plain = not args.fault and not args.dds_config
        if plain and s["estimate_error_mm"]["mean"] > 2 * max(ref["estimate_error_mm"]["mean"], 0.5):
            failures.append(f"mean estimate error {s['estimate_error_mm']['mean']} mm, more than twice the "
                            f"in-process {ref['estimate_error_mm']['mean']} mm")
    if s and args.lost:
        # The first allocation round after the kill that leaves the robot without a task.
        robot, at = args.lost.split("@")
        at = float(at)
        import csv
        with open(os.path.join(out, "assignments.csv")) as f:
            rows = [r for r in csv.DictReader(f) if float(r["t"]) > at and r["robot"] == robot]
        freed = [float(r["t"]) for r in rows if int(r["target_id"]) == -1]
        if not freed:
            failures.append(f"{robot} was never left without a task after its kill at {at} s")
        else:
            delay = freed[0] - at
            wall = delay / float(args.rate)
            print(f"{robot} killed at {at:.1f} s simulated; its loss acted on at {freed[0]:.2f} s: "
                  f"{delay:.2f} s simulated, {wall:.2f} s wall")
            if wall > 3.0:
                failures.append(f"loss acted on {wall:.2f} s wall after the kill (more than 3 s)")
        with open(os.path.join(out, "events.csv")) as f:
            late = [r for r in csv.DictReader(f) if r.get("robot") == robot and float(r["t"]) > at + 0.5]
        if late:
            failures.append(f"{robot} reported a task end after it was killed: {late[0]}")
    for f in failures:
        print("FAILED:", f)
    if failures:
        print("the runs' folders are kept in", work)
    else:
        shutil.rmtree(work, ignore_errors=True)  # two missions' logs and plots, some 7 MB
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
