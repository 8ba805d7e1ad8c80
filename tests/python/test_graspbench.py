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


# --- Acting (Scene.act) and a policy's loop (run_policy) ------------------------------------------

def translation(p_H):
    T = np.eye(4)
    T[:3, 3] = p_H
    return T


def test_default_action_set_is_the_papers():
    actions = graspbench.default_action_set()
    assert len(actions) == 4
    assert actions.names == ["approach+11mm", "approach-11mm", "lateral+8mm", "lateral-8mm"]
    assert np.array_equal(actions.p_H, [[0, 0, 0.011], [0, 0, -0.011], [0, 0.008, 0],
                                        [0, -0.008, 0]])
    assert actions.index_of("lateral+8mm") == 2 and actions.index_of("nope") == -1
    assert len(graspbench.ActionSet(lateral_step_m=0)) == 2
    with pytest.raises(ValueError):
        graspbench.ActionSet(approach_step_m=-1)


def act_once(assets, action, seed=0):
    scene = graspbench.Scene(assets, "box", seed)
    scene.grasp_scripted()
    before = scene.hand_target
    reading = scene.act(action)
    return scene, before, reading


@pytest.mark.parametrize("index", [0, 3])
def test_action_round_trip(assets, index):
    # The same action by index, by name and as its p_H gives the same reading (one code path,
    # GraspScene::ExecuteAction), and the hand was driven by exactly p_H in its own frame.
    actions = graspbench.default_action_set()
    p_H = actions.p_H[index]
    scene, before, by_index = act_once(assets, index)
    _, _, by_name = act_once(assets, actions.names[index])
    _, _, by_vector = act_once(assets, p_H)
    _, _, as_list = act_once(assets, [float(v) for v in p_H])
    for other in (by_name, by_vector, as_list):
        assert np.array_equal(by_index.taxels, other.taxels)
        assert np.array_equal(by_index.proprioception, other.proprioception)
        assert by_index.contact_links == other.contact_links
    assert scene.num_actions == 1
    assert np.allclose(scene.hand_target, before @ translation(p_H), rtol=0, atol=1e-12)
    # The measured hand follows its target (the hand is position controlled).
    moved = scene.hand_pose[:3, 3] - before[:3, 3]
    assert np.linalg.norm(moved - before[:3, :3] @ p_H) < 1e-5
    status = scene.lift()
    assert status in {"stable", "slipped", "dropped", "no_contact", "sim_fault"}
    assert scene.failure is not None


@pytest.mark.parametrize("object_id,seed,names", [
    ("box", 0, ["lateral+8mm", "approach-11mm"]),
    ("box", 5, ["approach+11mm"]),
    ("006_mustard_bottle", 1, ["lateral-8mm", "approach+11mm"]),
])
def test_actions_equal_cli_trial(assets, cli, tmp_path, object_id, seed, names):
    # `grasp trial --action NAME ...` executes the same actions after the same grasp: every
    # action's reading (each taxel's count, pad sums, opening), the hand's target, and the lift
    # of the last grasp are the program's.
    args = ["trial", "--object", object_id, "--seed", str(seed), "--dump-tactile", str(tmp_path)]
    for name in names:
        args += ["--action", name]
    status, line, stderr = cli(*args)
    assert status == 0, stderr
    actions = graspbench.default_action_set()
    scene = graspbench.Scene(assets, object_id, seed)
    scene.grasp_scripted()
    assert len(line["actions"]) == len(names)
    for k, (name, theirs) in enumerate(zip(names, line["actions"]), start=1):
        reading = scene.act(actions.index_of(name))
        assert theirs["action"] == name
        counts = read_tactile_counts(tmp_path / f"action{k}_tactile.txt")
        assert np.array_equal(np.rint(reading.taxels * 4095).astype(int), counts)
        assert reading.pad_sums == theirs["reading"]["pad_sums"]
        assert reading.opening_m == theirs["reading"]["opening_m"]
        assert reading.stalled == theirs["stalled"]
        assert reading.contact_links == theirs["contact_links"]
        assert scene.hand_target[:3, 3].tolist() == theirs["X_WH_commanded"]["p"]
    assert scene.lift() == line["status"]
    assert scene.failure == line["failure"]
    assert scene.lever_arm_m == line["lever_arm_m"]


def test_unknown_action_is_the_cli_error(assets, cli):
    expected = cli_error(cli, "trial", "--object", "box", "--action", "jump")
    assert expected == ("grasp trial: --action: unknown action 'jump' (the action set: "
                        "approach+11mm, approach-11mm, lateral+8mm, lateral-8mm)")
    scene = graspbench.Scene(assets, "box", 0)
    scene.grasp_scripted()
    with pytest.raises(ValueError) as error:
        scene.act("jump")
    # The same text; the CLI names its option, Python the call.
    assert str(error.value) == "graspbench.Scene.act: " + expected[len("grasp trial: --action: "):]


def test_an_action_changes_the_reading(assets):
    plain = graspbench.Scene(assets, "box", 0)
    grasped = plain.grasp_scripted()
    moved = plain.act([0.0, 0.0, 0.011])
    assert not np.array_equal(grasped.taxels, moved.taxels) or \
        not np.array_equal(grasped.proprioception, moved.proprioception)


def test_act_errors(assets):
    scene = graspbench.Scene(assets, "box", 0)
    with pytest.raises(RuntimeError, match="act\\(\\) before a grasp"):
        scene.act(0)
    scene.grasp_scripted()
    with pytest.raises(ValueError, match="action index 4 is not in \\[0, 4\\) \\(the action set: "
                                         "approach\\+11mm, approach-11mm, lateral\\+8mm"):
        scene.act(4)
    with pytest.raises(ValueError, match="action index -1 is not in"):
        scene.act(-1)
    with pytest.raises(ValueError, match="action index 99999999999999999999999 is not in"):
        scene.act(99999999999999999999999)
    with pytest.raises(ValueError, match="unknown action 'jump'"):
        scene.act("jump")
    with pytest.raises(ValueError, match="is not a 3-vector"):
        scene.act([0.0, 0.01])
    with pytest.raises(ValueError, match="is not a 3-vector"):
        scene.act(np.zeros((3, 1)))
    for bad in ([float("nan"), 0, 0], (0, float("inf"), 0), ["0", 0, 0], [True, 0, 0]):
        with pytest.raises(ValueError, match="is not 3 finite numbers"):
            scene.act(bad)
    with pytest.raises(ValueError, match="0.1 m long, more than 0.05 m"):
        scene.act([0.1, 0, 0])
    for bad in (True, 1.5, None, {"p_H": 0}):
        with pytest.raises(ValueError, match="is not an action"):
            scene.act(bad)
    assert scene.num_actions == 0  # nothing was executed
    scene.act(np.int64(1), actions=graspbench.default_action_set())
    scene.lift()
    with pytest.raises(RuntimeError, match="act\\(\\) after the lift"):
        scene.act(0)


def test_run_policy_lift_at_once_is_grasp_and_lift(assets):
    calls = []

    def lift_at_once(reading):
        calls.append(reading)
        return "lift"

    run = graspbench.run_policy(graspbench.Scene(assets, "box", 0), lift_at_once)
    scene = graspbench.Scene(assets, "box", 0)
    reading = scene.grasp_scripted()
    status = scene.lift()
    assert len(calls) == 1 and run.stop == "lift"
    assert len(run.readings) == 1 and run.actions == [] and run.p_H.shape == (0, 3)
    assert np.array_equal(run.readings[0].taxels, reading.taxels)
    assert np.array_equal(calls[0].taxels, reading.taxels)
    assert run.status == status
    assert run.failure == scene.failure and run.lever_arm_m == scene.lever_arm_m


def test_run_policy_acts_as_act(assets):
    answers = iter([2, [0.0, 0.0, -0.005], "lift"])
    run = graspbench.run_policy(graspbench.Scene(assets, "box", 5), lambda r: next(answers))
    scene = graspbench.Scene(assets, "box", 5)
    readings = [scene.grasp_scripted(), scene.act(2), scene.act([0.0, 0.0, -0.005])]
    status = scene.lift()
    assert run.stop == "lift" and run.actions == ["lateral+8mm", ""]
    assert np.array_equal(run.p_H, [[0, 0.008, 0], [0, 0, -0.005]])
    assert len(run.readings) == 3
    for mine, theirs in zip(run.readings, readings):
        assert np.array_equal(mine.taxels, theirs.taxels)
        assert np.array_equal(mine.proprioception, theirs.proprioception)
    assert run.status == status and run.failure == scene.failure


def test_run_policy_stops_at_max_actions(assets):
    calls = []

    def always_approach(reading):
        calls.append(reading)
        return 0

    run = graspbench.run_policy(graspbench.Scene(assets, "box", 0), always_approach,
                                max_actions=2)
    assert run.stop == "max_actions" and len(calls) == 2 and len(run.readings) == 3
    # The readings the policy kept are its own copies, valid after the loop.
    for kept, reading in zip(calls, run.readings):
        assert np.array_equal(kept.taxels, reading.taxels)
        assert kept.contact_links == reading.contact_links
    run = graspbench.run_policy(graspbench.Scene(assets, "box", 0), always_approach,
                                max_actions=0)
    assert run.stop == "max_actions" and len(run.readings) == 1 and len(calls) == 2
    with pytest.raises(ValueError, match="max_actions -1 is negative"):
        graspbench.run_policy(graspbench.Scene(assets, "box", 0), always_approach, max_actions=-1)


def test_failing_policy_names_the_trial(assets):
    def broken(reading):
        return 1 / 0

    with pytest.raises(graspbench.PolicyError) as error:
        graspbench.run_policy(graspbench.Scene(assets, "box", 3), broken)
    assert isinstance(error.value, RuntimeError)
    assert str(error.value) == ("graspbench.run_policy: trial (object 'box', seed 3), reading 0: "
                                "the policy raised ZeroDivisionError: division by zero")
    assert isinstance(error.value.__cause__, ZeroDivisionError)


@pytest.mark.parametrize("answer,text", [
    ("jump", "unknown action 'jump'"),
    (1.5, "1.5 \\(float\\) is not an action: .*, or \"lift\""),
    (None, "None \\(NoneType\\) is not an action"),
    (7, "action index 7 is not in \\[0, 4\\)"),
    ([0.0, float("nan"), 0.0], "p_H \\[0.0, nan, 0.0\\] is not 3 finite numbers"),
])
def test_policy_answer_not_an_action(assets, answer, text):
    with pytest.raises(ValueError, match="graspbench.run_policy: trial \\(object 'box', seed 0\\), "
                                         "reading 0: the policy's answer: " + text):
        graspbench.run_policy(graspbench.Scene(assets, "box", 0), lambda r: answer)
