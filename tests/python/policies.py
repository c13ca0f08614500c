"""Python policies for wrft's Python tests (and docs/python.md's examples)."""
import numpy as np


class ConstantVelocity:
    """NAVSIM's constant-velocity agent: straight ahead at the current speed, 8 x 0.5 s."""

    def sensor_config(self):
        return {"images": False}

    def plan(self, obs):
        v = float(obs["ego_velocity"][0])
        t = 0.5 * np.arange(1, 9)
        return np.stack([v * t, np.zeros(8), np.zeros(8)], axis=1)


class CameraMean:
    """Looks at the cameras (asks for them) and drives at constant velocity."""

    def sensor_config(self):
        return {"images": True, "rig": "navsim", "scale": 0.0625}

    def plan(self, obs):
        view = obs["stitched"]  # NAVSIM's three views side by side, [64, 256, 3] uint8
        assert view.dtype == np.uint8 and view.shape == (64, 256, 3)
        return ConstantVelocity().plan(obs)


class Raising:
    """Raises on its third call: the scenario must be recorded as failed with this traceback."""

    def __init__(self):
        self.calls = 0

    def sensor_config(self):
        return {"images": False}

    def plan(self, obs):
        self.calls += 1
        if self.calls == 3:
            raise ValueError("policy bug on call 3")
        return ConstantVelocity().plan(obs)


class WrongShape:
    """Returns [8, 2]: wrft must name the expected shape."""

    def sensor_config(self):
        return {"images": False}

    def plan(self, obs):
        return np.zeros((8, 2))
