"""The eel in MuJoCo (issue 15): the exported model loads, tracks our gait, and swims in
MuJoCo's ellipsoid fluid model.

The actuator series is `vertebra swim --format mjcf-ctrl` at 1 kHz (linear between samples);
the eel starts straight, holds the first targets for 0.5 s, then runs the series. Tracking is
measured from t = 1 s (after the first cycle: starting the wave from rest is a transient) every
10 ms: each platform's orientation relative to its base against our gait's Rx(yaw) Ry(pitch)
Rz(roll) R_home. Speed: the head's velocity along its own axis (toward the snout), averaged over
t in [1, 3] s, in body lengths (1.5 m) per cycle (1 Hz).
"""

import unittest

import mujoco
import numpy as np

from common import angle_between, cli, model_xml, read_csv, report, rx, ry, rz

RATE = 1000
DURATION = 3.0
LENGTH = 1.5
FREQUENCY = 1.0


class Swim:
    """One run of the exported eel on one gait (extra `vertebra swim` flags)."""

    def __init__(self, *gait):
        header, self.ctrl = read_csv(cli("swim", "--format", "mjcf-ctrl", "--rate", str(RATE),
                                         "--duration", str(DURATION), *gait))
        self.names = header[1:]
        _, self.bends = read_csv(self._bends(*gait))
        self.model = mujoco.MjModel.from_xml_string(model_xml("eel", "--eel"))
        self.data = mujoco.MjData(self.model)

    @staticmethod
    def _bends(*gait):
        """Our gait's bends (eel yaw, pitch, roll) from the swim CSV, as a small CSV."""
        text = cli("swim", "--format", "csv", "--rate", "100", "--duration", str(DURATION), *gait)
        lines = [line for line in text.splitlines() if not line.startswith("#")]
        out = ["t,k,yaw,pitch,roll"]
        for line in lines[1:]:
            cells = line.split(",")
            out.append(",".join(cells[:2] + cells[3:6]))
        return "\n".join(out)

    def run(self):
        m, d = self.model, self.data
        act = [m.actuator(n).id for n in self.names]
        bases = ["head"] + [f"v{k}_base" for k in range(2, 11)]
        base = [m.body(b).id for b in bases]
        platform = [m.body(f"v{k}_platform").id for k in range(1, 11)]
        head = m.body("head").id
        home = rz(np.pi / 4)
        bends = self.bends.reshape(-1, 10, 5)
        times, targets = self.ctrl[:, 0], self.ctrl[:, 1:]
        d.ctrl[act] = targets[0]
        mujoco.mj_step(m, d, nstep=int(round(0.5 / m.opt.timestep)))
        dt = m.opt.timestep
        worst = np.zeros(10)
        speeds = []
        for i in range(int(round(times[-1] / dt))):
            t = (i + 1) * dt
            j = min(int(t * RATE), len(times) - 2)
            f = t * RATE - j
            d.ctrl[act] = targets[j] * (1 - f) + targets[j + 1] * f
            mujoco.mj_step(m, d)
            sample = t * 100
            if t < 1.0 - 1e-9 or abs(sample - round(sample)) > 1e-6:
                continue
            s = int(round(sample))
            for k in range(10):
                yaw, pitch, roll = bends[s, k, 2:]
                relative = d.xmat[base[k]].reshape(3, 3).T @ d.xmat[platform[k]].reshape(3, 3)
                target = rx(yaw) @ ry(pitch) @ rz(roll) @ home
                worst[k] = max(worst[k], angle_between(relative, target))
            axis = -d.xmat[head].reshape(3, 3)[:, 2]
            speeds.append(float(np.dot(d.qvel[:3], axis)))
        self.worst = worst
        self.speed = np.mean(speeds) / LENGTH / FREQUENCY
        return self


class EelModel(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.forward = Swim().run()
        cls.backward = Swim("--backward").run()
        cls.long_wave = Swim("--wavelength", "1.0").run()
        report(f"eel, default gait (1 Hz, wavelength 0.6, tail 20 deg): mean head speed along "
               f"the body axis {cls.forward.speed:+.4f} body lengths per cycle; --backward "
               f"{cls.backward.speed:+.4f}; wavelength 1.0 {cls.long_wave.speed:+.4f}")
        report("eel tracking, largest platform orientation error per vertebra (rad): "
               + " ".join(f"{w:.2g}" for w in cls.forward.worst))

    def test_loads_with_thirty_actuators_and_the_fluid(self):
        m = self.forward.model
        self.assertEqual(m.nu, 30)
        self.assertEqual(self.forward.names[0], "v1_theta1")
        self.assertEqual(self.forward.names[-1], "v10_theta3")
        self.assertGreater(m.opt.density, 900)
        self.assertGreater(m.opt.viscosity, 0)
        fluid = [g for g in range(m.ngeom) if m.geom_fluid[g, 0] > 0]
        self.assertEqual(len(fluid), 11)  # the head, nine segments, the tail

    def test_every_platform_follows_the_gait(self):
        self.assertLess(self.forward.worst.max(), 1e-3)
        self.assertLess(self.backward.worst.max(), 1e-3)

    def test_the_backward_gait_swims_tail_first(self):
        self.assertLess(self.backward.speed, -0.01)

    def test_a_longer_wave_swims_head_first(self):
        # The default wavelength (0.6 body lengths) drifts tail first in this fluid model; see
        # the report above and the issue note.
        self.assertGreater(self.long_wave.speed, 0.01)


if __name__ == "__main__":
    unittest.main()
