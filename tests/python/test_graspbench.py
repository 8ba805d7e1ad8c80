"""graspbench against itself and against `grasp trial` (docs/python.md, issue 32).

(a) the same (object, seed) gives the same scene, image, cloud, reading and outcome twice;
(b) a trial from Python is the CLI's trial: the placement, every taxel, the pad sums, the opening
    and the status of `grasp trial --object X --seed N`;
(c) bad input is a ValueError with the CLI's text, never a crash.
"""
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import graspbench

# A built-in shape (no mirror needed) and a YCB object (its mesh with GRASP_YCB_DIR, else the
# stand-in the CLI uses as well).
TRIALS = [("box", 0), ("box", 5), ("006_mustard_bottle", 1), ("006_mustard_bottle", 0)]


def run_python_trial(assets, object_id, seed, observe=True):
    scene = graspbench.Scene(assets, object_id, seed)
    depth = scene.depth_image() if observe else None
    cloud = scene.cloud() if observe else None
    reading = scene.grasp_scripted()
    return scene, depth, cloud, reading, scene.lift()


def read_tactile_counts(path):
    """The 12-bit counts of tactile.txt (WriteReadingFiles; "." is 0): pads x rows x cols."""
    pads = []
    for line in pathlib.Path(path).read_text().splitlines():
        if line.startswith("pad "):
            pads.append([])
        elif line.strip().startswith("r") and "|" in line:
            row = int(line.split("|")[0].strip()[1:])
            pads[-1].append((row, [0 if v == "." else int(v) for v in line.split("|")[1].split()]))
    # The file prints the top row first: sort back to row 0 first.
    return np.array([[values for _, values in sorted(rows)] for rows in pads])


@pytest.mark.parametrize("object_id,seed", TRIALS[:2])
def test_same_seed_same_trial(assets, object_id, seed):
    first = run_python_trial(assets, object_id, seed)
    second = run_python_trial(assets, object_id, seed)
    scene1, depth1, cloud1, reading1, status1 = first
    scene2, depth2, cloud2, reading2, status2 = second
    assert np.array_equal(scene1.initial_pose, scene2.initial_pose)
    assert depth1.dtype == np.float32 and depth1.ndim == 2 and depth1.max() > 0
    assert np.array_equal(depth1, depth2)
    assert cloud1.shape[1] == 3 and cloud1.shape[0] > 0
    assert np.array_equal(cloud1, cloud2)
    assert np.array_equal(reading1.taxels, reading2.taxels)
    assert np.array_equal(reading1.joints, reading2.joints)
    assert reading1.pad_sums == reading2.pad_sums
    assert status1 == status2
    # The view is rendered once: asking again gives the same array.
    assert np.array_equal(scene1.depth_image(), depth1)


def test_another_seed_another_placement(assets):
    a = graspbench.Scene(assets, "box", 0).initial_pose
    b = graspbench.Scene(assets, "box", 1).initial_pose
    assert not np.array_equal(a, b)


@pytest.mark.parametrize("object_id,seed", TRIALS)
@pytest.mark.parametrize("observe", [False, True], ids=["blind", "observed"])
def test_reading_equals_cli_trial(assets, cli, tmp_path, object_id, seed, observe):
    status, line, stderr = cli("trial", "--object", object_id, "--seed", str(seed),
                               "--dump-tactile", str(tmp_path))
    assert status == 0, stderr
    # Observing first must not change the grasp: the camera has its own random stream.
    scene, _, _, reading, outcome = run_python_trial(assets, object_id, seed, observe)
    assert scene.objects == line["objects"]
    assert scene.initial_pose[:3, 3].tolist() == line["X_WO_initial"]["p"]
    taxels = reading.taxels
    counts = read_tactile_counts(tmp_path / "tactile.txt")
    assert taxels.shape == counts.shape
    assert taxels.shape[0] == len(line["reading"]["pad_sums"])
    assert np.array_equal(np.rint(taxels * 4095).astype(int), counts)
    assert reading.pad_sums == line["reading"]["pad_sums"]
    assert reading.taxels.sum(axis=(1, 2)) == pytest.approx(line["reading"]["pad_sums"], rel=1e-12)
    assert reading.opening_m == line["reading"]["opening_m"]
    assert reading.proprioception[-1] == reading.opening_m
    assert len(reading.joints) == len(reading.proprioception_names) - 2
    assert reading.stalled == line["stalled"]
    assert reading.contact_links == line["contact_links"]
    assert outcome == line["status"]
    assert scene.failure == line["failure"]
    assert scene.lever_arm_m == line["lever_arm_m"]


def cli_error(cli, *args):
    status, _, stderr = cli(*args)
    assert status == 2, stderr
    prefix = "grasp: error: "
    assert stderr.startswith(prefix), stderr
    return stderr[len(prefix):].strip()


def test_unknown_object_is_the_cli_error(assets, cli):
    expected = cli_error(cli, "trial", "--object", "no_such_object", "--seed", "0")
    with pytest.raises(ValueError) as error:
        graspbench.Scene(assets, "no_such_object", 0)
    assert str(error.value) == expected


@pytest.mark.parametrize("seed", ["-1", "18446744073709551616", "99999999999999999999"])
def test_seed_out_of_range_is_the_cli_error(assets, cli, seed):
    expected = cli_error(cli, "trial", "--object", "box", "--seed", seed)
    with pytest.raises(ValueError) as error:
        graspbench.Scene(assets, "box", int(seed))
    # The same parser and text; the CLI names its option, Python the argument.
    assert expected.startswith("grasp trial: --seed: ")
    assert str(error.value) == "graspbench.Scene: seed: " + expected[len("grasp trial: --seed: "):]


def test_largest_seed_is_accepted(assets):
    assert graspbench.Scene(assets, "box", 2**64 - 1).seed == 2**64 - 1


@pytest.mark.parametrize("seed", [1.5, "3", None, True])
def test_seed_not_an_integer(assets, seed):
    with pytest.raises(ValueError, match="graspbench.Scene: seed: .* is not a non-negative integer"):
        graspbench.Scene(assets, "box", seed)


def test_bad_config_file_is_a_value_error():
    with pytest.raises(ValueError) as error:
        graspbench.Assets(sim="no/such/sim.yaml")
    assert "no/such/sim.yaml" in str(error.value)


def test_calls_out_of_order_are_runtime_errors(assets):
    scene = graspbench.Scene(assets, "box", 0)
    assert scene.failure is None
    with pytest.raises(RuntimeError, match="before a grasp"):
        scene.lift()
    scene.grasp_scripted()
    with pytest.raises(RuntimeError, match="grasped already"):
        scene.grasp_scripted()
    with pytest.raises(RuntimeError, match="view is taken before a grasp"):
        scene.depth_image()
    scene.lift()
    with pytest.raises(RuntimeError, match="lifted already"):
        scene.lift()


def test_assets_found_from_any_directory(tmp_path):
    # Outside the source tree the build's module finds the assets above its own file.
    env = {k: v for k, v in os.environ.items() if k != "GRASP_ASSETS_DIR"}
    done = subprocess.run(
        [sys.executable, "-c", "import graspbench; print(graspbench.Assets().assets_dir)"],
        cwd=tmp_path, env=env, capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert (pathlib.Path(done.stdout.strip()) / "configs" / "reproduce.yaml").is_file()


def test_snapshots_equal_cli_panels(assets, cli, tmp_path):
    status, line, stderr = cli("trial", "--object", "box", "--seed", "0",
                               "--snapshots", str(tmp_path / "cli"))
    assert status == 0, stderr
    scene = graspbench.Scene(assets, "box", 0)
    placed = scene.snapshot(tmp_path / "placed.png")
    assert placed.dtype == np.uint8 and placed.ndim == 3 and placed.shape[2] == 3
    scene.grasp_scripted()
    scene.snapshot(str(tmp_path / "grasp.png"))
    # Taking snapshots does not change the trial.
    assert scene.lift() == line["status"]
    scene.snapshot(tmp_path / "lift.png")
    for mine, theirs in [("placed", "0_placed"), ("grasp", "1_grasp"), ("lift", "2_lift")]:
        assert (tmp_path / f"{mine}.png").read_bytes() == \
            (tmp_path / "cli" / f"{theirs}.png").read_bytes(), mine


@pytest.mark.parametrize("args", [(None, "box", 0), ("not assets", "box", 0)])
def test_wrong_argument_types_are_type_errors(assets, args):
    # Not a crash: pybind11's TypeError (Assets may not be None).
    with pytest.raises(TypeError):
        graspbench.Scene(*args)
    with pytest.raises(TypeError):
        graspbench.Scene(assets, None, 0)


def test_bad_clearance_and_snapshot_path_are_value_errors(assets):
    scene = graspbench.Scene(assets, "box", 0)
    with pytest.raises(ValueError, match="clearance nan is not in"):
        scene.grasp_scripted(float("nan"))
    with pytest.raises(ValueError, match="cannot write PNG"):
        scene.snapshot("/nonexistent/folder/panel.png")
