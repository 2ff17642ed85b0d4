#!/usr/bin/env python3
"""What a user of the installed airground gets (README, "Use it as a library").

examples: `cmake --install` of the build into a temporary prefix; the C++ example
    (examples/cpp) configured with only -DCMAKE_PREFIX_PATH=<prefix> and built; it and the
    Python example (examples/python, PYTHONPATH from the prefix) run on a photo and on the
    demo frame with its camera, and must print the detections `airground detect` prints
    (ids, corners and poses to 1e-6). The installed CMake files name no path of the build
    or source tree, and the installed program runs.
deb: `cpack -G DEB`, then the package's file list and declared dependencies.

Standard library only; run by ctest with Debian's interpreter.
"""

import argparse
import glob
import json
import os
import shutil
import subprocess
import sys


def run(cmd, **kwargs):
    print("+", " ".join(cmd), flush=True)
    done = subprocess.run(cmd, capture_output=True, text=True, check=False, **kwargs)
    if done.returncode != 0:
        sys.stdout.write(done.stdout)
        sys.stderr.write(done.stderr)
        raise SystemExit(f"FAILED ({done.returncode}): {' '.join(cmd)}")
    return done.stdout


def fail(message):
    raise SystemExit("FAILED: " + message)


def parse_example(text):
    """The examples' lines → {id: {"corners": [...8], "pose": [...13] or None}} in order."""
    markers = []
    for line in text.splitlines():
        words = line.split()
        if len(words) > 2 and words[0] == "marker" and words[2] == "corners":
            markers.append({"id": int(words[1]), "corners": [float(w) for w in words[3:11]], "pose": None})
        elif len(words) > 2 and words[0] == "marker" and words[2] == "pose":
            numbers = [float(w) for w in words[4:7] + words[8:17]]
            markers[-1]["pose"] = numbers
    return markers


def compare(name, printed, cli, with_pose):
    if [m["id"] for m in printed] != [d["id"] for d in cli]:
        fail(f"{name}: ids {[m['id'] for m in printed]}, airground detect: {[d['id'] for d in cli]}")
    for m, d in zip(printed, cli):
        expected = [x for corner in d["corners"] for x in corner]
        if max(abs(a - b) for a, b in zip(m["corners"], expected)) > 1e-6:
            fail(f"{name}: marker {m['id']} corners {m['corners']}, airground detect: {expected}")
        if with_pose:
            if m["pose"] is None or "pose" not in d:
                fail(f"{name}: marker {m['id']} has no pose")
            expected = d["pose"]["t"] + d["pose"]["R"]
            if max(abs(a - b) for a, b in zip(m["pose"], expected)) > 1e-6:
                fail(f"{name}: marker {m['id']} pose {m['pose']}, airground detect: {expected}")
    print(f"{name}: {len(printed)} markers, the same as airground detect")


def examples(args):
    work = args.work
    prefix = os.path.join(work, "prefix")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    run(["cmake", "--install", args.build, "--prefix", prefix])

    # The installed CMake package names nothing of this machine's build or source tree.
    for path in glob.glob(os.path.join(prefix, "lib*", "**", "*.cmake"), recursive=True) + \
            glob.glob(os.path.join(prefix, "lib*", "**", "*.pc"), recursive=True):
        with open(path, encoding="utf-8") as f:
            text = f.read()
        for tree in (os.path.realpath(args.build), os.path.realpath(args.source)):
            if tree in text:
                fail(f"{path} names {tree}")
    pc_env = dict(os.environ, PKG_CONFIG_PATH=glob.glob(os.path.join(prefix, "lib*", "pkgconfig"))[0])
    pc_version = run(["pkg-config", "--modversion", "airground"], env=pc_env).strip()
    pc_libs = run(["pkg-config", "--libs", "airground"], env=pc_env)
    if "-lairground_perception" not in pc_libs or os.path.realpath(prefix) not in pc_libs:
        fail(f"pkg-config --libs airground: {pc_libs}")
    version = run([os.path.join(prefix, "bin", "airground"), "--version"])
    print(version.splitlines()[0], "(pkg-config:", pc_version + ")")
    if version.splitlines()[0] != f"airground {pc_version}":
        fail(f"airground --version says {version.splitlines()[0]}, pkg-config {pc_version}")

    example_build = os.path.join(work, "example-build")
    configure = run(["cmake", "-S", os.path.join(args.source, "examples", "cpp"), "-B", example_build, "-G", "Ninja",
                     f"-DCMAKE_PREFIX_PATH={prefix}"])
    found_in = [line for line in configure.splitlines() if "airground " in line and " from " in line]
    if not found_in or os.path.realpath(prefix) not in os.path.realpath(found_in[0].split(" from ", 1)[1]):
        fail(f"the example did not find airground in {prefix}: {found_in}")
    run(["cmake", "--build", example_build, "-j2"])
    cpp_example = os.path.join(example_build, "detect_markers")

    python_path = glob.glob(os.path.join(prefix, "lib*", "python3*", "*-packages"))
    if len(python_path) != 1:
        fail(f"no single Python package folder under {prefix}/lib: {python_path}")
    env = dict(os.environ, PYTHONPATH=python_path[0], PYTHONDONTWRITEBYTECODE="1")
    python_example = [args.python, os.path.join(args.source, "examples", "python", "detect_markers.py")]
    where = run([args.python, "-c", "import airground; print(airground.__file__)"], env=env)
    if not os.path.realpath(where.strip()).startswith(os.path.realpath(prefix)):
        fail(f"import airground found {where.strip()}, not the installed module")

    cases = [("photo", [args.photo, "--dict", "6X6_250"], False)]
    if args.demo_dir:
        cases.append(("demo frame", [os.path.join(args.demo_dir, "frame.png"), "--camera",
                                     os.path.join(args.demo_dir, "camera.xml"), "--marker-size", "0.1"], True))
    for name, case_args, with_pose in cases:
        cli = json.loads(run([args.airground, "detect", *case_args]).splitlines()[0])["detections"]
        if not cli:
            fail(f"{name}: airground detect found nothing")
        compare(f"C++ example, {name}", parse_example(run([cpp_example, *case_args])), cli, with_pose)
        compare(f"Python example, {name}", parse_example(run(python_example + case_args, env=env)), cli, with_pose)
    shutil.rmtree(prefix)  # the install is large; the example build stays for inspection


def deb(args):
    work = args.work
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    run(["cpack", "-G", "DEB", "--config", os.path.join(args.build, "CPackConfig.cmake"), "-B", work])
    debs = glob.glob(os.path.join(work, "airground_*.deb"))
    if len(debs) != 1:
        fail(f"cpack made {debs}")
    package = debs[0]
    print("package:", os.path.basename(package))
    files = run(["dpkg-deb", "-c", package])
    names = {line.split()[5].lstrip(".") for line in files.splitlines()}
    expected = [
        "/usr/bin/airground",
        "/usr/lib/libairground_core.so", "/usr/lib/libairground_perception.so",
        "/usr/lib/libairground_calib.so", "/usr/lib/libairground_control.so",
        "/usr/lib/libairground_mission.so", "/usr/lib/libairground_distributed.so",
        f"/usr/lib/libairground_perception.so.{args.soversion}",
        "/usr/include/airground/core/result.h", "/usr/include/airground/core/version.h",
        "/usr/include/airground/perception/marker_detector.h",
        "/usr/include/airground/mission/dds_bus.h",
        "/usr/lib/cmake/airground/airgroundConfig.cmake",
        "/usr/lib/cmake/airground/airgroundConfigVersion.cmake",
        "/usr/lib/cmake/airground/airgroundTargets.cmake",
        "/usr/lib/pkgconfig/airground.pc",
        "/usr/lib/python3/dist-packages/airground/__init__.py",
        "/usr/lib/python3/dist-packages/airground/__init__.pyi",
        "/usr/lib/python3/dist-packages/airground/py.typed",
        "/usr/share/airground_msgs/package.xml",
        "/usr/share/airground_msgs/msg/Target.msg",
        "/usr/share/airground/idl/airground_msgs.idl",
        "/usr/share/doc/airground/README.md",
        "/usr/share/doc/airground/perception.md",
        "/usr/share/doc/airground/examples/cpp/detect_markers.cpp",
    ]
    missing = [name for name in expected if name not in names]
    if missing:
        fail(f"the package lacks {missing}")
    if not any(n.startswith("/usr/lib/python3/dist-packages/airground/_airground.cpython-") for n in names):
        fail("the package lacks the extension module")
    strays = [n for n in names if "/test_" in n or "gtest" in n or n.endswith(".o")]
    if strays:
        fail(f"the package holds test files: {strays}")
    print(f"{len(names)} entries, every expected file there")
    depends = run(["dpkg-deb", "-f", package, "Depends"]).strip()
    print("Depends:", depends)
    declared = [d.strip().split(" ")[0] for d in depends.split(",")]
    for needed in ("libc6", "libstdc++6", "libvisp-core3.5", "libvisp-detection3.5", "libopencv-core406",
                   "libopencv-contrib406", "libyaml-cpp0.7", "libddsc0debian", "python3", "python3-numpy"):
        if needed not in declared:
            fail(f"Depends lacks {needed}: {depends}")
    os.remove(package)
    shutil.rmtree(os.path.join(work, "_CPack_Packages"), ignore_errors=True)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("what", choices=["examples", "deb"])
    parser.add_argument("--build", required=True)
    parser.add_argument("--source", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--airground")
    parser.add_argument("--python", default=sys.executable)
    parser.add_argument("--photo")
    parser.add_argument("--demo-dir")
    parser.add_argument("--soversion")
    args = parser.parse_args()
    examples(args) if args.what == "examples" else deb(args)
    print("ok")


if __name__ == "__main__":
    main()
