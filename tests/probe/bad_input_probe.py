#!/usr/bin/env python3
"""Bad-input probe (issue 16): mutates valid files of every format airground reads and runs
the command that reads each one under a timeout.

A mutated input FAILS when the command
  - dies of a signal (crash, abort),
  - does not end within the timeout (hang),
  - exits 0 although the mutation is certainly invalid (an empty file, a fifo, /dev/zero, a
    folder, NaN/inf or a value of the wrong type where a number is expected, 100 000 nested
    brackets, a duplicated key), or
  - exits non-zero with an error that is not exactly one line on stderr.
Mutations that may leave the file valid (truncation, byte flips, huge numbers, long
comments, other image sizes) only have to end, without a signal, with exit 0 or one line.

Every input gets a verdict line; the summary counts failures by format and mutation. The
mutations are drawn from a fixed seed, so a run is the same every time. Only the standard
library is used.

usage: bad_input_probe.py --airground BUILD/airground --corpus tests/fuzz/corpus
                          [--format NAME ...] [--count N] [--seed S] [--timeout 10]
                          [--keep DIR] [--list]
"""

import argparse
import os
import random
import re
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import zlib

# --------------------------------------------------------------------------- mutations

NUMBER = re.compile(rb"(?<![\w.])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?(?![\w.])")

HUGE = [b"1e308", b"-1e308", b"1e400", b"1e-320", b"9223372036854775808", b"-9223372036854775809",
        b"4294967298", b"1e30", b"-1e30", b"123456789012345678901234567890"]
NONFINITE = {"yaml": [b".nan", b"nan", b".inf", b"-.inf", b"inf", b"-inf"],
             "xml": [b"nan", b"inf", b"-inf", b"NaN"],
             "json": [b"NaN", b"Infinity", b"-Infinity", b"nan"],
             "csv": [b"nan", b"inf", b"-inf"]}
WRONG_TYPE = {"yaml": [b"[1, 2]", b"{a: 1}", b"\"text\"", b"", b"~", b"true", b"[]", b"{}"],
              "xml": [b"abc", b"", b"<x>1</x>", b"1 2"],
              "json": [b"[1, 2]", b"{\"a\": 1}", b"\"text\"", b"null", b"true", b"[]", b"{}"],
              "csv": [b"abc", b"", b"1 2", b"0x10"]}


def value_numbers(data, kind, skip_line=None):
    """Spans of the numbers that are values of the file (not in comments, headers, tags)."""
    spans = []
    offset = 0
    for line in data.split(b"\n"):
        body = line
        if kind in ("yaml", "csv"):
            body = line.split(b"#", 1)[0]
            if body.startswith(b"%"):  # a directive such as OpenCV's %YAML:1.0
                body = b""
        if skip_line is not None and skip_line(line):
            body = b""
        if kind == "xml":
            # only the text between tags, never a tag's name or the <?xml version?> header
            for m in re.finditer(rb">([^<]*)<", body):
                for n in NUMBER.finditer(m.group(1)):
                    spans.append((offset + m.start(1) + n.start(), offset + m.start(1) + n.end()))
        else:
            for n in NUMBER.finditer(body):
                spans.append((offset + n.start(), offset + n.end()))
        offset += len(line) + 1
    return spans


def replace_span(data, span, new):
    return data[:span[0]] + new + data[span[1]:]


def png_chunk(tag, payload):
    return struct.pack(">I", len(payload)) + tag + payload + struct.pack(">I", zlib.crc32(tag + payload))


def grey_png(width, height, rng):
    """A valid 8-bit grey PNG of the size given, rows of a random grey level and noise."""
    row_level = [rng.randrange(256) for _ in range(min(height, 64))]
    raw = bytearray()
    for y in range(height):
        raw.append(0)
        raw.extend(bytes([row_level[y % len(row_level)]]) * width)
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr) +
            png_chunk(b"IDAT", zlib.compress(bytes(raw), 6)) + png_chunk(b"IEND", b""))


class Mutation:
    """One mutated input: bytes to write (or a special file), what was done, and whether the
    result is certainly invalid (then exit 0 is a failure)."""

    def __init__(self, case, what, data=None, special=None, invalid=False):
        self.case, self.what, self.data, self.special, self.invalid = case, what, data, special, invalid


def truncated(data, rng, min_valid):
    """The file cut at a random length; certainly invalid below min_valid bytes."""
    cut = rng.randrange(0, len(data))
    return Mutation("truncate", "cut to %d of %d bytes" % (cut, len(data)), data[:cut], invalid=(cut < min_valid))


def flipped(data, rng):
    """One to four random bytes changed."""
    out = bytearray(data)
    where = sorted(rng.randrange(len(out)) for _ in range(rng.randint(1, 4)))
    for i in where:
        out[i] ^= rng.randrange(1, 256)
    return Mutation("byteflip", "bytes flipped at %s" % where, bytes(out))


def mutate_text(data, kind, rng, case, skip_line=None):
    numbers = value_numbers(data, kind, skip_line)
    if case == "truncate":
        return truncated(data, rng, min_valid=1)
    if case == "byteflip":
        return flipped(data, rng)
    if case in ("huge", "nonfinite", "wrongtype") and numbers:
        span = rng.choice(numbers)
        pool = {"huge": HUGE, "nonfinite": NONFINITE[kind], "wrongtype": WRONG_TYPE[kind]}[case]
        new = rng.choice(pool)
        line = data[:span[0]].count(b"\n") + 1
        return Mutation(case, "line %d: %r -> %r" % (line, data[span[0]:span[1]].decode(), new.decode()),
                        replace_span(data, span, new), invalid=(case != "huge"))
    if case == "nesting":
        if kind == "xml":
            cut = data.find(b"<", 1)
            deep = b"<a>" * 100000
            return Mutation(case, "100000 nested tags", data[:max(cut, 0)] + deep + data[max(cut, 0):], invalid=True)
        span = rng.choice(numbers) if numbers else (0, 0)
        return Mutation(case, "100000 nested '[' at byte %d" % span[0],
                        replace_span(data, span, b"[" * 100000), invalid=True)
    if case == "longcomment":
        if kind == "xml":
            cut = data.find(b"<name>")
            cut = cut if cut >= 0 else data.find(b">") + 1
            return Mutation(case, "60 KB comment at byte %d" % cut,
                            data[:cut] + b"<!--" + b"x" * 60000 + b"-->" + data[cut:])
        if kind == "json":
            return Mutation(case, "60 KB string line", data + b"\"" + b"x" * 60000 + b"\"\n", invalid=True)
        # after a first line such as OpenCV's "%YAML:1.0", which must come first
        cut = data.find(b"\n") + 1 if data.startswith(b"%") else 0
        return Mutation(case, "60 KB comment line", data[:cut] + b"# " + b"x" * 60000 + b"\n" + data[cut:])
    if case == "dupkey" and kind == "yaml":
        lines = data.split(b"\n")
        keys = [i for i, l in enumerate(lines) if re.match(rb"^[A-Za-z_]\w*:", l)]
        if keys:
            i = rng.choice(keys)
            return Mutation(case, "top-level key of line %d repeated" % (i + 1),
                            b"\n".join(lines[:i + 1] + [lines[i]] + lines[i + 1:]), invalid=True)
    # the case does not apply to this file: a byte flip instead
    return mutate_text(data, kind, rng, "byteflip")


def mutate_png(data, rng, case):
    if case == "truncate":
        return truncated(data, rng, min_valid=8)  # not even the PNG signature
    if case == "byteflip":
        return flipped(data, rng)
    if case == "header":
        # IHDR's width and height replaced (CRC fixed), the pixel data left as it was
        w, h = rng.choice([(0, 240), (320, 0), (0x7FFFFFFF, 1), (1, 0x7FFFFFFF), (65536, 65536), (40000, 8), (1, 1)])
        ihdr = struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0)
        i = data.find(b"IHDR") - 4
        fixed = data[:i] + png_chunk(b"IHDR", ihdr) + data[i + 25:]
        return Mutation(case, "IHDR says %dx%d" % (w, h), fixed)
    # "size": a valid image of an unusual size
    w, h = rng.choice([(1, 1), (2, 2), (320, 1), (320, 2), (1, 240), (3, 3), (40000, 8), (33000, 2), (7, 1), (64, 64)])
    return Mutation("size", "valid %dx%d grey PNG" % (w, h), grey_png(w, h, rng))


FORMAT_NAMES = ["world", "camera_xml", "camera_yaml", "dictionary", "pose_pairs", "extrinsics", "body_poses",
                "dataset_yaml", "ground_truth", "image"]
# what is there instead of the file
SPECIALS = {"fifo": "a fifo no one writes", "devzero": "a link to /dev/zero", "folder": "a folder",
            "missing": "no such file"}

# --------------------------------------------------------------------------- formats


class Format:
    """A file format: a valid file, how to mutate it, the command that reads it."""

    def __init__(self, name, kind, valid, command, cases, place=None, skip_line=None, variants=None):
        self.name, self.kind, self.valid, self.command = name, kind, valid, command
        self.cases, self.place, self.skip_line = cases, place, skip_line
        # extra arguments taken in turn, one round of the cases each (e.g. the detector)
        self.variants = variants or [[]]


TEXT_CASES = ["truncate", "byteflip", "huge", "nonfinite", "wrongtype", "nesting", "longcomment", "dupkey",
              "nonfinite", "wrongtype", "special"]
PNG_CASES = ["truncate", "byteflip", "header", "size", "size", "special"]


def run(cmd, timeout, cwd):
    """(verdict class, exit code or signal name, stderr) of one command under a timeout."""
    proc = subprocess.Popen(cmd, cwd=cwd, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, start_new_session=True)
    try:
        _, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        return "hang", "no end within %g s" % timeout, b""
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    if proc.returncode < 0:
        return "signal", signal.Signals(-proc.returncode).name, err
    return "exit", proc.returncode, err


class Probe:
    def __init__(self, args):
        self.args = args
        self.work = tempfile.mkdtemp(prefix="airground-probe-")
        self.A = os.path.abspath(args.airground)
        self.corpus = os.path.abspath(args.corpus)

    def setup(self):
        """Valid inputs made by airground itself: a 2-frame dataset, 5 pose pairs."""
        base = os.path.join(self.work, "base")
        cam = os.path.join(self.corpus, "camera_xml", "docs_visp_camera.xml")
        self.must([self.A, "dataset", "generate", "--out", base, "--frames", "2", "--seed", "1",
                   "--camera", cam, "--no-progress"])
        self.base = base
        self.image = os.path.join(base, "images", "000000.png")
        self.camera = cam
        synth = os.path.join(self.work, "synth")
        self.must([self.A, "calib", "synth", "extrinsics", "--out", synth, "--pairs", "5", "--seed", "1"])
        self.pairs = os.path.join(synth, [f for f in os.listdir(synth) if "pairs" in f and f.endswith(".yaml")][0])

    def must(self, cmd):
        r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, timeout=120)
        if r.returncode != 0:
            sys.exit("probe: set-up command failed: %s\n%s" % (" ".join(cmd), r.stderr.decode(errors="replace")))

    def formats(self):
        C = lambda *p: os.path.join(self.corpus, *p)
        A, img, cam, images = self.A, self.image, self.camera, os.path.join(self.base, "images")
        live = [A, "live", "--source", images, "--max-frames", "2", "--stats-period", "0"]
        return [
            Format("world", "yaml", C("world", "probe_small_world.yaml"),
                   lambda f, o: [A, "mission", "--world", f, "--out", o, "--quiet"], TEXT_CASES),
            Format("camera_xml", "xml", cam,
                   lambda f, o: [A, "detect", img, "--camera", f, "--marker-size", "0.1"], TEXT_CASES),
            Format("camera_yaml", "yaml", C("camera_yaml", "docs_opencv_camera.yaml"),
                   lambda f, o: [A, "detect", img, "--camera", f, "--marker-size", "0.1"], TEXT_CASES),
            Format("dictionary", "yaml", C("dictionary", "docs_dictionary.yml"),
                   lambda f, o: [A, "detect", img, "--dict", f], TEXT_CASES),
            Format("pose_pairs", "yaml", self.pairs,
                   lambda f, o: [A, "calib", "extrinsics", "--pairs", f, "-o", os.path.join(o, "e.yaml")], TEXT_CASES),
            Format("extrinsics", "yaml", C("extrinsics", "docs_extrinsics.yaml"),
                   lambda f, o: live + ["--camera", cam, "--marker-size", "0.1", "--extrinsics", f], TEXT_CASES),
            Format("body_poses", "csv", C("body_pose_file", "docs_poses.csv"),
                   lambda f, o: live + ["--camera", cam, "--marker-size", "0.1", "--extrinsics",
                                        C("extrinsics", "docs_extrinsics.yaml"), "--pose-source", f], TEXT_CASES),
            Format("dataset_yaml", "yaml", os.path.join(self.base, "dataset.yaml"),
                   lambda d, o: [A, "dataset", "eval", d, "--detector", "opencv", "--no-progress"], TEXT_CASES,
                   place="dataset.yaml", skip_line=self._made_by_filter()),
            Format("ground_truth", "json", os.path.join(self.base, "ground_truth.jsonl"),
                   lambda d, o: [A, "dataset", "eval", d, "--detector", "opencv", "--no-progress"],
                   [c for c in TEXT_CASES if c != "dupkey"], place="ground_truth.jsonl"),
            Format("image", "png", img, lambda f, o: [A, "detect", f], PNG_CASES,
                   variants=[["--detector", d] for d in ("robust", "apriltag", "opencv")]),
        ]

    def _made_by_filter(self):
        state = {"in": False}

        def skip(line):
            # made_by is free-form: any value there is valid
            if re.match(rb"^\S", line):
                state["in"] = line.startswith(b"made_by:")
                return state["in"]
            return state["in"]
        return skip

    def mutation(self, fmt, rng, i):
        case = fmt.cases[i % len(fmt.cases)]
        if case == "special":
            special = list(SPECIALS)[(i // len(fmt.cases)) % len(SPECIALS)]
            return Mutation(special, SPECIALS[special], special=special, invalid=True)
        data = open(fmt.valid, "rb").read()
        if fmt.kind == "png":
            return mutate_png(data, rng, case)
        return mutate_text(data, fmt.kind, rng, case, fmt.skip_line)

    def materialise(self, fmt, m, slot):
        """Writes the input; returns (the path given to the command, its output folder)."""
        d = os.path.join(self.work, fmt.name, "%03d" % slot)
        os.makedirs(d)
        out = os.path.join(d, "out")
        if fmt.place:  # a dataset folder: a copy of the valid one with one file replaced
            ds = os.path.join(d, "ds")
            shutil.copytree(self.base, ds)
            target = os.path.join(ds, fmt.place)
            given = ds
        else:
            target = os.path.join(d, "input" + os.path.splitext(fmt.valid)[1])
            given = target
        if os.path.lexists(target):
            os.remove(target)
        if m.special == "fifo":
            os.mkfifo(target)
        elif m.special == "devzero":
            os.symlink("/dev/zero", target)
        elif m.special == "folder":
            os.makedirs(target)
        elif m.special == "missing":
            pass
        else:
            with open(target, "wb") as f:
                f.write(m.data)
        return given, out, target

    def probe(self, fmt):
        rng = random.Random("%d:%s" % (self.args.seed, fmt.name))
        failures = []
        for i in range(self.args.count):
            m = self.mutation(fmt, rng, i)
            given, out, target = self.materialise(fmt, m, i)
            variant = fmt.variants[(i // len(fmt.cases)) % len(fmt.variants)]
            cls, code, err = run(fmt.command(given, out) + variant, self.args.timeout, os.path.dirname(out))
            # a line ends at \n or \r only (str.splitlines would also split at \x1c-\x1e, \x85, ...)
            lines = re.split(r"\r\n|\n|\r", err.decode(errors="replace")) if err else []
            if lines and lines[-1] == "":
                lines.pop()
            if cls == "hang":
                verdict = "FAIL hang: %s" % code
            elif cls == "signal":
                verdict = "FAIL signal %s" % code
            elif code == 0 and m.invalid:
                verdict = "FAIL exit 0 on invalid input"
            elif code != 0 and (len(lines) != 1 or not err.endswith(b"\n")):
                verdict = "FAIL exit %d with %d lines on stderr" % (code, len(lines))
            else:
                verdict = "ok   exit %d" % code
            tail = ""
            if lines:
                tail = " | " + (lines[0][:160] if code != 0 or cls != "exit" else lines[-1][:100])
                if len(lines) > 1:
                    tail += " (+%d lines)" % (len(lines) - 1)
            print("%-4s %s#%03d %-11s %s%s -> %s%s" % ("FAIL" if verdict.startswith("FAIL") else "ok", fmt.name, i,
                                                       m.case, m.what[:80], " ".join([""] + variant), verdict[5:], tail),
                  flush=True)
            if verdict.startswith("FAIL"):
                why = verdict[5:].split(":")[0]
                failures.append((fmt.name, m.case, "not one line" if " lines on stderr" in why else why))
                if self.args.keep and m.data is not None:
                    os.makedirs(self.args.keep, exist_ok=True)
                    keep = os.path.join(self.args.keep, "%s_%03d_%s%s" % (fmt.name, i, m.case, os.path.splitext(target)[1]))
                    with open(keep, "wb") as f:
                        f.write(m.data)
            if not self.args.keep:
                shutil.rmtree(os.path.dirname(out), ignore_errors=True)
        return failures


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--airground", help="the program (build/airground)")
    p.add_argument("--corpus", help="tests/fuzz/corpus (valid inputs)")
    p.add_argument("--format", action="append", help="probe only these formats (repeat)")
    p.add_argument("--count", type=int, default=50, help="mutated inputs per format")
    p.add_argument("--seed", type=int, default=16)
    p.add_argument("--timeout", type=float, default=10.0, help="seconds a command may take")
    p.add_argument("--keep", help="folder to keep the failing inputs in")
    p.add_argument("--list", action="store_true", help="list the formats and exit")
    args = p.parse_args()
    if args.list:
        print("\n".join(FORMAT_NAMES))
        return 0
    if not args.airground or not args.corpus:
        p.error("--airground and --corpus are required")
    probe = Probe(args)
    probe.setup()
    formats = [f for f in probe.formats() if not args.format or f.name in args.format]
    if args.format and len(formats) != len(set(args.format)):
        sys.exit("probe: unknown format in %s (known: %s)" % (args.format, ", ".join(FORMAT_NAMES)))
    failures = []
    total = 0
    try:
        for fmt in formats:
            failures += probe.probe(fmt)
            total += args.count
    finally:
        shutil.rmtree(probe.work, ignore_errors=True)
    print("probe: %d inputs, %d failed" % (total, len(failures)))
    counts = {}
    for f in failures:
        counts[f] = counts.get(f, 0) + 1
    for (name, case, why), n in sorted(counts.items()):
        print("probe: FAIL %-12s %-11s %-28s x%d" % (name, case, why, n))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
