"""Camera renders (TinyRenderer, no GPU): RGB for videos; RGB-D and segmentation for locating.

Rendering costs milliseconds (320x240 ~6 ms), so it is done sparsely, never every tick.
"""

from __future__ import annotations

import numpy as np
import pybullet as p


def render_rgb(world, target_m, size=(480, 360), distance_m=0.6, yaw_deg=60.0, pitch_deg=-25.0):
    """An RGB image (H, W, 3) uint8 of the scene looking at ``target_m``."""
    w, h = size
    view = p.computeViewMatrixFromYawPitchRoll(
        list(target_m), distance_m, yaw_deg, pitch_deg, 0, 2, physicsClientId=world.client
    )
    proj = p.computeProjectionMatrixFOV(50, w / h, 0.01, 5.0, physicsClientId=world.client)
    _, _, rgba, _, _ = p.getCameraImage(
        w, h, view, proj, renderer=p.ER_TINY_RENDERER, physicsClientId=world.client
    )
    return np.reshape(np.asarray(rgba, dtype=np.uint8), (h, w, 4))[:, :, :3]
