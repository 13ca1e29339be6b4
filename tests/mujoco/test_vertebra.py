"""One vertebra in MuJoCo (issue 15): MuJoCo's constraint solver closes the loops of the exported
model by itself; driven to our inverse kinematics' joints it must land on our orientation.

For each preset, 50 random valid poses (seeded) of our `vertebra ik` in the home working mode:
ctrl = θ from home with gravity off, settle, then the platform's orientation must be ours to
1e-6 rad and both rod ends on their C_i to 1e-9 (design units). The paper's Fig. 13 direct
example must land on our home-assembly solution.
"""

import json
import math
import os
import random
import unittest

import mujoco
import numpy as np

from common import (
    PRESETS,
    ROOT,
    angle_between,
    cli_json,
    model_xml,
    report,
    settle,
    wrap_near,
    ypr,
)

POSES = 50


def load(preset):
    model = mujoco.MjModel.from_xml_string(model_xml(preset, "--design", preset))
    model.opt.gravity[:] = 0
    return model, mujoco.MjData(model)


def drive(model, data, theta):
    """From qpos0 (home), ctrl = θ (each moved by turns next to its joint's home), settle."""
    mujoco.mj_resetData(model, data)
    for i, name in enumerate(["theta1", "theta2", "theta3"]):
        joint = model.actuator(name).trnid[0]
        home = model.qpos0[model.jnt_qposadr[joint]]
        data.ctrl[model.actuator(name).id] = wrap_near(theta[i], home)
    return settle(model, data)


def errors(model, data, rotation):
    """(orientation error, largest rod-end gap to its site C_i, largest to our C_i)."""
    platform = data.body("platform")
    angle = angle_between(platform.xmat.reshape(3, 3), rotation)
    gaps, ours = [], []
    radius = [np.linalg.norm(model.site("c1").pos), np.linalg.norm(model.site("c2").pos)]
    for i in (1, 2):
        end = data.site(f"rod{i}_end").xpos
        gaps.append(np.linalg.norm(end - data.site(f"c{i}").xpos))
        ours.append(np.linalg.norm(end - radius[i - 1] * rotation[:, i - 1]))
    return angle, max(gaps), max(ours)


class VertebraModel(unittest.TestCase):
    def test_loads_with_the_named_parts_and_home_as_qpos0(self):
        for preset in PRESETS:
            model, data = load(preset)
            home = cli_json("ik", "--design", preset, "--yaw", str(math.pi / 4), "--pitch", "0",
                            "--roll", "0")["solutions"][0]["theta"]
            for i, joint in enumerate(["crank1", "crank2", "yaw"]):
                self.assertAlmostEqual(model.qpos0[model.jnt_qposadr[model.joint(joint).id]],
                                       home[i], places=12)
            self.assertEqual(model.nu, 3)
            mujoco.mj_forward(model, data)
            angle, gap, _ = errors(model, data, ypr(math.pi / 4, 0, 0))
            self.assertLess(angle, 1e-12, preset)
            self.assertLess(gap, 1e-12, preset)

    def test_crank_range_is_the_base_clearance(self):
        model, _ = load("parallel-actuators")
        low, high = model.jnt_range[model.joint("crank1").id]
        self.assertAlmostEqual(math.sqrt(0.5) * math.sin(low), -0.2, places=12)
        self.assertAlmostEqual(high, math.pi - low, places=12)
        self.assertTrue(model.jnt_limited[model.joint("pitch").id])

    def test_random_valid_poses_land_on_our_inverse_kinematics(self):
        rng = random.Random(15)
        for preset in PRESETS:
            model, data = load(preset)
            worst = [0.0, 0.0, 0.0]
            tried = done = 0
            while done < POSES:
                tried += 1
                self.assertLess(tried, 20 * POSES, f"{preset}: too few valid poses")
                o = (math.pi / 4 + rng.uniform(-0.6, 0.6), rng.uniform(-0.5, 0.5),
                     rng.uniform(-0.5, 0.5))
                solutions = cli_json("ik", "--design", preset, "--yaw", repr(o[0]), "--pitch",
                                     repr(o[1]), "--roll", repr(o[2]))["solutions"]
                home_mode = [s for s in solutions if s["working_mode"] == [1, 1] and s["valid"]]
                if not home_mode:
                    continue
                drive(model, data, home_mode[0]["theta"])
                measured = errors(model, data, ypr(*o))
                worst = [max(w, m) for w, m in zip(worst, measured)]
                self.assertLess(measured[0], 1e-6, f"{preset} at {o}")
                self.assertLess(measured[1], 1e-9, f"{preset} at {o}")
                self.assertLess(measured[2], 1e-9, f"{preset} at {o}")
                done += 1
            report(f"{preset}: {POSES} random valid poses ({tried} drawn): largest orientation "
                   f"error {worst[0]:.3g} rad, rod end to its C_i site {worst[1]:.3g}, to our "
                   f"C_i {worst[2]:.3g} (design units)")

    def test_fig13_direct_example_lands_on_our_home_assembly_solution(self):
        with open(os.path.join(ROOT, "tests", "vectors", "paper.json"), encoding="utf-8") as f:
            example = json.load(f)["direct"][0]
        theta = example["theta"]
        ours = cli_json("dk", "--design", "parallel-actuators", "--theta",
                        ",".join(repr(t) for t in theta))["solutions"][0]
        self.assertEqual(ours["assembly_mode"], 1)
        model, data = load("parallel-actuators")
        drive(model, data, theta)
        rotation = ypr(ours["yaw"], ours["pitch"], ours["roll"])
        angle, gap, _ = errors(model, data, rotation)
        self.assertLess(angle, 1e-6)
        self.assertLess(gap, 1e-9)
        paper = example["solutions"][0]
        for joint, value in [("pitch", paper["pitch"]), ("roll", paper["roll"])]:
            q = data.qpos[model.jnt_qposadr[model.joint(joint).id]]
            self.assertLess(abs(q - value), paper["looseTolerance"], joint)
        report(f"Fig. 13 direct example: MuJoCo lands {angle:.3g} rad from our home-assembly "
               f"solution (pitch {ours['pitch']:.6f}, roll {ours['roll']:.6f}), rod gap {gap:.3g}")


if __name__ == "__main__":
    unittest.main()
