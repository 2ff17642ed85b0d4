"""The Python module airground (python/): the same detections, camera files, calibration and
planner commands as the program and the C++ libraries, and bad arguments as ValueError or
OSError with the program's one-line messages.

Run by ctest with Debian's interpreter:
    AIRGROUND=build/airground PYTHONPATH=build/python /usr/bin/python3 -m unittest test_airground
"""

import ast
import json
import math
import os
import subprocess
import tempfile
import unittest

import numpy as np

import airground

AIRGROUND = os.environ.get("AIRGROUND", "airground")
PHOTO = "/usr/share/doc/opencv-doc/opencv4/html/singlemarkersoriginal.jpg"
DEMO_DIR = os.environ.get("AIRGROUND_DEMO_DIR", "")
CHESSBOARDS = [f"/usr/share/doc/opencv-doc/examples/data/left0{k}.jpg" for k in range(1, 7)]


def run_cli(*args):
    """`airground ARGS` → (exit code, stdout, stderr)."""
    done = subprocess.run([AIRGROUND, *args], capture_output=True, text=True, check=False)
    return done.returncode, done.stdout, done.stderr


def cli_detections(*args):
    code, out, err = run_cli("detect", *args)
    if code != 0:
        raise AssertionError(f"airground detect failed: {err}")
    return json.loads(out.splitlines()[0])["detections"]


def cli_error(*args):
    """The one line `airground` prints on stderr, without its "airground CMD: " prefix."""
    code, _, err = run_cli(*args)
    assert code != 0, args
    lines = err.splitlines()
    assert len(lines) == 1, err
    return lines[0].split(": ", 1)[1]


class DetectTest(unittest.TestCase):
    def assert_same_as_cli(self, found, cli):
        self.assertEqual(list(found.ids), [d["id"] for d in cli])
        self.assertEqual(found.corners.shape, (len(cli), 4, 2))
        self.assertEqual(found.corners.dtype, np.float64)
        expected = np.array([d["corners"] for d in cli], dtype=np.float64).reshape(-1, 4, 2)
        np.testing.assert_allclose(found.corners, expected, rtol=0, atol=1e-6)
        self.assertEqual(list(found.bit_errors), [d["bit_errors"] for d in cli])
        if found.corner_confidence is None:
            self.assertTrue(all("corner_confidence" not in d for d in cli))
        else:
            self.assertEqual(found.corner_confidence.shape, (len(cli), 4))
            expected = np.array([d["corner_confidence"] for d in cli], dtype=np.float64).reshape(-1, 4)
            np.testing.assert_allclose(found.corner_confidence, expected, atol=1e-4)  # the CLI writes 4 decimals

    @unittest.skipUnless(os.path.exists(PHOTO), "opencv-doc's photo")
    def test_photo_gives_the_cli_corners(self):
        image = airground.read_image(PHOTO)
        self.assertEqual(image.dtype, np.uint8)
        self.assertEqual(image.ndim, 2)
        found = airground.detect(image, dictionary="6X6_250")
        self.assertEqual(len(found), 6)
        self.assertIsNone(found.poses)
        self.assert_same_as_cli(found, cli_detections(PHOTO, "--dict", "6X6_250"))
        self.assertEqual(found.corner_confidence.shape, (6, 4))
        # The baseline has no corner refiner: no confidence, as the CLI prints none.
        baseline = airground.detect(image, dictionary="6X6_250", detector="opencv")
        self.assertIsNone(baseline.corner_confidence)
        self.assert_same_as_cli(baseline, cli_detections(PHOTO, "--dict", "6X6_250", "--detector", "opencv"))

    @unittest.skipUnless(os.path.exists(PHOTO), "opencv-doc's photo")
    def test_bgr_and_non_contiguous_images_give_the_same_corners(self):
        grey = airground.read_image(PHOTO)
        # Equal channels: OpenCV's BGR-to-grey conversion gives the grey image back exactly.
        bgr = np.dstack([grey, grey, grey])
        reference = airground.detect(grey, dictionary="6X6_250")
        from_bgr = airground.detect(bgr, dictionary="6X6_250")
        np.testing.assert_array_equal(from_bgr.ids, reference.ids)
        np.testing.assert_array_equal(from_bgr.corners, reference.corners)
        strided = np.zeros((grey.shape[0], grey.shape[1] * 2), np.uint8)
        strided[:, ::2] = grey
        from_view = airground.detect(strided[:, ::2], dictionary="6X6_250")
        np.testing.assert_array_equal(from_view.corners, reference.corners)

    @unittest.skipUnless(DEMO_DIR, "the build's demo frame")
    def test_poses_are_the_cli_poses(self):
        frame = os.path.join(DEMO_DIR, "frame.png")
        camera_file = os.path.join(DEMO_DIR, "camera.xml")
        cli = cli_detections(frame, "--camera", camera_file, "--marker-size", "0.1")
        for camera in (camera_file, airground.read_camera(camera_file)):
            found = airground.detect(airground.read_image(frame), camera=camera, marker_size=0.1)
            self.assert_same_as_cli(found, cli)
            self.assertEqual(found.poses.shape, (len(cli), 4, 4))
            for k, d in enumerate(cli):
                np.testing.assert_allclose(found.poses[k, :3, 3], d["pose"]["t"], atol=1e-9)
                np.testing.assert_allclose(found.poses[k, :3, :3].ravel(), d["pose"]["R"], atol=1e-9)
                np.testing.assert_allclose(found.poses[k, 3], [0, 0, 0, 1])
                self.assertAlmostEqual(found.reprojection_error_px[k], d["reprojection_error_px"], places=9)
                self.assertEqual(bool(found.ambiguous[k]), d["ambiguous"])

    def test_an_image_without_markers_gives_empty_arrays(self):
        found = airground.detect(np.full((120, 160), 128, np.uint8))
        self.assertEqual(len(found), 0)
        self.assertEqual(found.ids.shape, (0,))
        self.assertEqual(found.corners.shape, (0, 4, 2))


class BadArgumentsTest(unittest.TestCase):
    def assert_value_error(self, expected, call, *args, **kwargs):
        with self.assertRaises(ValueError) as raised:
            call(*args, **kwargs)
        message = str(raised.exception)
        self.assertNotIn("\n", message)
        self.assertIn(expected, message)
        return message

    def test_a_float_image_is_refused_naming_its_type(self):
        self.assert_value_error("expected a uint8 array, got float32", airground.detect,
                                np.zeros((10, 10), np.float32))

    def test_a_one_dimensional_array_is_refused_naming_its_shape(self):
        self.assert_value_error("got a 1-D array of shape 100", airground.detect, np.zeros(100, np.uint8))

    def test_an_empty_array_is_refused(self):
        self.assert_value_error("image: empty image (0x0)", airground.detect, np.zeros((0, 0), np.uint8))

    def test_four_channels_are_refused(self):
        self.assert_value_error("got a 3-D array of shape 10x10x4", airground.detect,
                                np.zeros((10, 10, 4), np.uint8))

    def test_an_unknown_dictionary_is_refused_naming_it_as_the_cli_does(self):
        image = np.zeros((64, 64), np.uint8)
        message = self.assert_value_error("'7X7_NOPE'", airground.detect, image, dictionary="7X7_NOPE")
        if os.path.exists(PHOTO):
            self.assertEqual(message, cli_error("detect", PHOTO, "--dict", "7X7_NOPE"))

    def test_non_positive_sizes_are_refused(self):
        image = np.zeros((64, 64), np.uint8)
        self.assert_value_error("marker_px must be positive and finite", airground.detect, image, marker_px=0)
        self.assert_value_error("marker_size must be positive and finite", airground.detect, image,
                                camera=airground.Camera(500, 500, 32, 32), marker_size=float("nan"))

    def test_a_pose_needs_camera_and_marker_size(self):
        image = np.zeros((64, 64), np.uint8)
        self.assert_value_error("a pose needs both", airground.detect, image, marker_size=0.1)

    def test_a_missing_camera_file_is_an_os_error_naming_it_as_the_cli_does(self):
        missing = "/nonexistent/camera.xml"
        with self.assertRaises(OSError) as raised:
            airground.detect(np.zeros((64, 64), np.uint8), camera=missing, marker_size=0.1)
        self.assertEqual(str(raised.exception), "/nonexistent/camera.xml: no such file")
        if os.path.exists(PHOTO):
            self.assertEqual(str(raised.exception),
                             cli_error("detect", PHOTO, "--camera", missing, "--marker-size", "0.1"))
        with self.assertRaises(OSError):
            airground.read_camera(missing)

    def test_a_malformed_camera_file_is_a_value_error_naming_file_and_field(self):
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "camera.xml")
            with open(path, "w", encoding="utf-8") as f:
                f.write("<?xml version=\"1.0\"?>\n<root><camera><name>camera</name>"
                        "<image_width>64</image_width><image_height>64</image_height>"
                        "<model><type>perspectiveProjWithoutDistortion</type><px>oops</px><py>1</py>"
                        "<u0>1</u0><v0>1</v0></model></camera></root>\n")
            message = self.assert_value_error(path, airground.read_camera, path)
            self.assertIn("px", message)
            if os.path.exists(PHOTO):
                self.assertEqual(message, cli_error("detect", PHOTO, "--camera", path, "--marker-size", "0.1"))

    def test_a_missing_image_file_is_an_os_error(self):
        with self.assertRaises(OSError) as raised:
            airground.read_image("/nonexistent/photo.png")
        self.assertEqual(str(raised.exception), "/nonexistent/photo.png: no such file")

    def test_a_file_that_is_no_image_is_a_value_error(self):
        with tempfile.NamedTemporaryFile("w", suffix=".png") as f:
            f.write("not an image")
            f.flush()
            self.assert_value_error(f.name, airground.read_image, f.name)


class CameraFilesTest(unittest.TestCase):
    def test_visp_xml_and_opencv_yaml_round_trip(self):
        visp = airground.Camera(600.5, 601.25, 320.125, 240.5, 640, 480, kud=0.01, kdu=-0.0099)
        opencv = airground.Camera(600.5, 601.25, 320.125, 240.5, 640, 480,
                                  distortion=(0.1, -0.05, 0.001, -0.002, 0.01))
        with tempfile.TemporaryDirectory() as folder:
            for name, camera in (("camera.xml", visp), ("camera.yaml", opencv)):
                path = os.path.join(folder, name)
                airground.write_camera(path, camera)
                back = airground.read_camera(path)
                self.assertEqual(back.model, camera.model)
                for field in ("px", "py", "u0", "v0", "kud", "kdu", "width", "height"):
                    self.assertAlmostEqual(getattr(back, field), getattr(camera, field), places=9, msg=field)
                self.assertEqual(back.distortion is None, camera.distortion is None)
            np.testing.assert_allclose(opencv.matrix, [[600.5, 0, 320.125], [0, 601.25, 240.5], [0, 0, 1]])

    def test_writing_opencv_distortion_as_visp_xml_is_a_value_error(self):
        camera = airground.Camera(600, 600, 320, 240, distortion=(0.1, 0, 0, 0, 0))
        with tempfile.TemporaryDirectory() as folder:
            with self.assertRaises(ValueError):
                airground.write_camera(os.path.join(folder, "camera.xml"), camera)

    def test_writing_into_a_missing_folder_is_an_os_error(self):
        with self.assertRaises(OSError) as raised:
            airground.write_camera("/nonexistent/camera.yaml", airground.Camera(600, 600, 320, 240))
        self.assertIn("/nonexistent/camera.yaml: cannot write", str(raised.exception))

    def test_an_unknown_extension_is_a_value_error(self):
        with self.assertRaises(ValueError):
            airground.write_camera("/tmp/camera.txt", airground.Camera(600, 600, 320, 240))


@unittest.skipUnless(all(os.path.exists(p) for p in CHESSBOARDS), "opencv-doc's chessboard photos")
class CalibrationTest(unittest.TestCase):
    def test_the_same_calibration_as_the_cli(self):
        with tempfile.TemporaryDirectory() as folder:
            yaml = os.path.join(folder, "camera.yaml")
            code, _, err = run_cli("calib", "intrinsics", *CHESSBOARDS, "--pattern", "chessboard", "--cols", "9",
                                   "--rows", "6", "--square", "0.025", "--model", "opencv", "--yaml", yaml)
            self.assertEqual(code, 0, err)
            cli = airground.read_camera(yaml)
        result = airground.calibrate_intrinsics(CHESSBOARDS, pattern="chessboard", cols=9, rows=6, square=0.025,
                                                model="opencv")
        self.assertEqual(result.model, "opencv")
        self.assertEqual(len(result.views), len(CHESSBOARDS))
        self.assertEqual(result.not_found, [])
        self.assertLess(result.rms_px, 1.0)
        for field in ("px", "py", "u0", "v0", "width", "height"):
            self.assertAlmostEqual(getattr(result.camera, field), getattr(cli, field), places=6, msg=field)
        np.testing.assert_allclose(result.camera.distortion, cli.distortion, atol=1e-9)
        # Arrays work as well as paths.
        arrays = airground.calibrate_intrinsics([airground.read_image(p) for p in CHESSBOARDS], cols=9, rows=6,
                                                square=0.025)
        self.assertAlmostEqual(arrays.camera.px, result.camera.px, places=9)

    def test_bad_arguments_are_value_errors(self):
        with self.assertRaises(ValueError):
            airground.calibrate_intrinsics(CHESSBOARDS, pattern="hexagons")
        with self.assertRaises(ValueError):
            airground.calibrate_intrinsics(CHESSBOARDS[:1], cols=9, rows=6)  # too few views
        with self.assertRaises(ValueError):
            airground.calibrate_intrinsics(CHESSBOARDS, cols=9, rows=6, model="fisheye")


class PlannerTest(unittest.TestCase):
    def test_both_planners_drive_toward_a_free_goal(self):
        free = np.full(360, np.inf)
        for planner in ("dwa", "gd-dwa"):
            command = airground.compute_velocity(free, (0.0, 0.0, 0.0), (2.0, 0.0), planner=planner)
            self.assertEqual(command.status, "moving")
            self.assertGreater(command.linear, 0.0)
            self.assertLessEqual(command.linear, 0.22 + 1e-12)
            self.assertGreater(command.cost_evaluations, 0)
            v, w = command
            self.assertEqual((v, w), (command.linear, command.angular))

    def test_a_goal_to_the_left_turns_left(self):
        command = airground.compute_velocity(np.full(360, np.inf), (0.0, 0.0, 0.0), (0.0, 2.0),
                                             velocity=(0.1, 0.0))
        self.assertGreater(command.angular, 0.0)

    def test_a_wall_ahead_stops_the_robot(self):
        ranges = np.full(360, np.inf)
        ranges[:30] = ranges[-30:] = 0.15  # ±30° at 15 cm
        command = airground.compute_velocity(ranges, (0.0, 0.0, 0.0), (2.0, 0.0), planner="dwa",
                                             velocity=(0.0, 0.0))
        self.assertEqual(command.linear, 0.0)

    def test_a_goal_reached_gives_zero(self):
        command = airground.compute_velocity(np.full(360, np.inf), (1.0, 1.0, 0.0), (1.02, 1.0))
        self.assertEqual(command.status, "goal_reached")
        self.assertEqual(tuple(command), (0.0, 0.0))

    def test_invalid_input_is_a_value_error_naming_the_field(self):
        with self.assertRaises(ValueError) as raised:
            airground.compute_velocity(np.full(360, np.inf), (math.nan, 0.0, 0.0), (1.0, 0.0))
        self.assertIn("pose", str(raised.exception))
        with self.assertRaises(ValueError):
            airground.compute_velocity(np.zeros((2, 2)), (0, 0, 0), (1, 0))
        with self.assertRaises(ValueError):
            airground.compute_velocity(np.full(360, np.inf), (0, 0), (1, 0))
        with self.assertRaises(ValueError) as raised:
            airground.compute_velocity(np.full(360, np.inf), (0, 0, 0), (1, 0), planner="teb")
        self.assertIn("'teb'", str(raised.exception))


class ModuleTest(unittest.TestCase):
    def test_version_is_the_programs(self):
        _, out, _ = run_cli("--version")
        self.assertEqual(out.splitlines()[0], f"airground {airground.__version__}")
        self.assertIn("OpenCV", airground.dependency_versions)

    def test_every_function_has_a_docstring_and_a_stub(self):
        stubs = os.path.join(os.path.dirname(airground.__file__), "__init__.pyi")
        with open(stubs, encoding="utf-8") as f:
            text = f.read()
        stubbed = {node.name for node in ast.parse(text).body
                   if isinstance(node, (ast.FunctionDef, ast.ClassDef))}
        for name in airground.__all__:
            self.assertTrue(getattr(airground, name).__doc__, name)
            self.assertIn(name, stubbed)


if __name__ == "__main__":
    unittest.main()
