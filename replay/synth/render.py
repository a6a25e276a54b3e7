"""The frame loop: background, shadows, vehicles, lens distortion, sensor noise and ground truth."""

from __future__ import annotations

import functools
import math
from collections.abc import Iterator
from dataclasses import dataclass

import cv2
import numpy as np
from scipy.special import ndtri

from replay.ground_truth import GroundTruth
from replay.synth.backdrop import build_panorama
from replay.synth.background import Footprint, GroundAndSky, Raster
from replay.synth.lighting import Lighting
from replay.synth.look import make_look
from replay.synth.spec import Scenario
from replay.synth.texture import noise_tile
from replay.synth.truth import lane_boundaries, object_truth, vanishing_point
from replay.synth.vehicles import VehiclePainter, shadow_footprint
from replay.synth.world import collision_frame, frame_camera, frame_pose, vehicle_state
from stages.camera import CameraModel

_NOISE_STREAM = 6
_HOOD_STREAM = 7
_MAX_VIEW_SCALE = 2.0  # the undistorted view of a distorted camera is at most this much larger
_MAX_TAN = 3.0  # and covers at most ~72 degrees off axis
# A wider lens (a rear fisheye) gets a view out to ~80 degrees, allowed to be larger so that its
# centre keeps the camera's resolution; it costs time, but the picture has no smeared borders.
_WIDE_MAX_TAN = 6.0
_WIDE_VIEW_SCALE = 4.0
_MARGIN = 16  # px of undistortion map kept around the image for the principal-point shake
MIN_VISIBLE_FRACTION = 0.1  # below this share of its pixels unoccluded a vehicle is not "visible"


@dataclass(frozen=True)
class SynthFrame:
    """One rendered frame and its ground truth."""

    index: int
    timestamp_ns: int
    image: np.ndarray  # (H, W, 3) uint8 BGR
    ground_truth: GroundTruth


@functools.lru_cache(maxsize=4)
def gaussian_lut(sigma: float) -> np.ndarray:
    """Integer Gaussian noise for each of 256 equiprobable byte values (inverse CDF, tails at 2.7 sigma).

    One random byte per sample through this table is several times faster than drawing normals; the
    quantiles are scaled so that the table's standard deviation is exactly ``sigma``.
    """
    q = ndtri((np.arange(256) + 0.5) / 256.0)
    scale = sigma
    for _ in range(20):  # rounding and the cut tails change the spread: correct the scale for them
        lut = np.rint(q * scale)
        spread = float(lut.std())
        if spread == 0 or abs(spread - sigma) < 1e-3:
            break
        scale *= sigma / spread
    return np.clip(lut, -127, 127).astype(np.int8).reshape(256, 1)


def hood_layer(width: int, height: int, fraction: float, seed: int) -> tuple[np.ndarray, np.ndarray] | None:
    """The bonnet: a camera-fixed (alpha, colour) layer, a shallow arc with a dark glossy gradient."""
    if fraction <= 0:
        return None
    rng = np.random.default_rng([seed, _HOOD_STREAM])
    x = (np.arange(width) - (width - 1) / 2) / (width / 2)
    # The top edge curves down towards the sides, as a bonnet seen from behind the windscreen.
    top = height * (1.0 - fraction) + height * fraction * 0.35 * x**2
    rows = np.arange(height)[:, None]
    alpha = np.clip(rows - top[None, :] + 0.5, 0.0, 1.0).astype(np.float32)
    paint = np.float32(rng.uniform(30, 60)) + np.array(rng.uniform(-8, 8, 3), np.float32)  # dark, near grey
    depth = np.clip((rows - top[None, :]) / max(1.0, height * fraction), 0.0, 1.0)
    # A soft highlight along the top edge (the reflected sky), darker towards the bottom.
    shade = 1.25 - 0.6 * depth + 0.3 * np.exp(-((x[None, :] * 2.5) ** 2)) * (1.0 - depth)
    colour = (paint[None, None, :] * shade[..., None]).astype(np.float32)
    return alpha[..., None], colour


def add_noise(image: np.ndarray, sigma: float, seed: int, index: int) -> np.ndarray:
    """``image`` plus seeded, independent Gaussian noise per pixel and channel, rounded to grey levels."""
    if sigma <= 0:
        return image
    rng = np.random.default_rng([seed, _NOISE_STREAM, index])
    draws = np.frombuffer(rng.bytes(image.size), np.uint8).reshape(image.shape)
    return cv2.add(image, cv2.LUT(draws, gaussian_lut(float(sigma))), dtype=cv2.CV_8U)


@dataclass(frozen=True)
class _View:
    """Where the scene is drawn: the camera itself, or (distorted lens) a wider pinhole remapped after."""

    raster: Raster
    undistorted: np.ndarray | None  # (H + 2m, W + 2m, 2) normalised coordinates of output pixels

    @classmethod
    def for_camera(cls, camera: CameraModel) -> _View:
        if camera.distortion_model == "none" or not any(camera.distortion):
            return cls(Raster(camera.width, camera.height, camera.fx, camera.fy, camera.cx, camera.cy), None)
        m = _MARGIN
        u, v = np.meshgrid(np.arange(-m, camera.width + m), np.arange(-m, camera.height + m))
        xy = camera.undistort_pixels(np.column_stack([u.ravel(), v.ravel()]).astype(np.float64))
        xy = xy.reshape(u.shape + (2,))
        wide = bool(np.abs(xy[m:-m, m:-m]).max() > _MAX_TAN)
        max_tan, max_scale = (_WIDE_MAX_TAN, _WIDE_VIEW_SCALE) if wide else (_MAX_TAN, _MAX_VIEW_SCALE)
        xy = np.clip(xy, -max_tan, max_tan)
        inner = xy[m:-m, m:-m]
        lo, hi = inner.reshape(-1, 2).min(axis=0), inner.reshape(-1, 2).max(axis=0)
        # Keep the centre resolution unless that would make the view unreasonably large.
        f = min(
            camera.fx,
            max_scale * camera.width / (hi[0] - lo[0]),
            max_scale * camera.height / (hi[1] - lo[1]),
        )
        pad = 2
        width = int(math.ceil((hi[0] - lo[0]) * f)) + 2 * pad + 1
        height = int(math.ceil((hi[1] - lo[1]) * f)) + 2 * pad + 1
        raster = Raster(
            width,
            height,
            f,
            f * camera.fy / camera.fx,
            pad - lo[0] * f,
            pad - lo[1] * f * camera.fy / camera.fx,
        )
        return cls(raster, xy.astype(np.float32))

    def distort(self, image: np.ndarray, camera: CameraModel, shift: tuple[float, float]) -> np.ndarray:
        """Resample the pinhole view into the distorted camera image, principal point shifted by ``shift``."""
        assert self.undistorted is not None
        m = _MARGIN
        warp = np.array([[1.0, 0.0, m - shift[0]], [0.0, 1.0, m - shift[1]]])
        xy = cv2.warpAffine(
            self.undistorted,
            warp,
            (camera.width, camera.height),
            flags=cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP,
            borderMode=cv2.BORDER_REPLICATE,
        )
        r = self.raster
        map_x = xy[..., 0] * np.float32(r.fx) + np.float32(r.cx)
        map_y = xy[..., 1] * np.float32(r.fy) + np.float32(r.cy)
        return cv2.remap(image, map_x, map_y, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)


def synthesize(scenario: Scenario) -> Iterator[SynthFrame]:
    """Render ``scenario`` frame by frame (a generator: one frame in memory at a time).

    Per frame: ``timestamp_ns = start_ns + round(i * 1e9 / fps)``; ``ground_truth.shake_offset`` is the
    image motion of far content near the centre caused by the shake (principal-point shift plus
    the pitch's ``-fy * tan(extra_pitch)``), so far static content moves by
    ``shake_offset[t] - shake_offset[t - 1]`` between frames.
    """
    camera = scenario.camera
    look = make_look(scenario.weather, scenario.seed)
    view = _View.for_camera(camera)
    scene = GroundAndSky(
        scenario,
        view.raster,
        look,
        build_panorama(scenario.weather, scenario.seed),
        noise_tile(scenario.seed),
    )
    painter = VehiclePainter(scenario, view.raster, look)
    collision = collision_frame(scenario)
    distorted = view.undistorted is not None
    hood = hood_layer(camera.width, camera.height, scenario.hood_fraction, scenario.seed)
    light = Lighting(
        scenario.lighting, camera.width, camera.height, camera.horizon_row(), scenario.seed, scenario.fps
    )
    for i in range(scenario.n_frames):
        pose = frame_pose(scenario, i)
        cam = frame_camera(camera, pose)
        states = [vehicle_state(v, pose.t_s, scenario) for v in scenario.vehicles]
        # A vehicle that has reached the ego vehicle in its lane is gone (the drive is over for it).
        states = [s for s in states if not s.collided]
        shadows: list[Footprint] = []
        if look.shadow_strength > 0:
            shadows = [shadow_footprint(s, look) for s in states]
        # A distorted camera's principal-point shift is applied when remapping, not in the view.
        shift = (0.0, 0.0) if distorted else pose.shift_px
        background = scene.render(pose, shift, shadows)
        image = np.clip(background + 0.5, 0.0, 255.0).astype(np.uint8)
        ids = np.zeros(image.shape[:2], np.uint8)
        rotation = cam.rotation_level_to_camera()
        drawn = painter.draw(image, ids, states[:254], rotation, shift, pose.ego)
        if distorted:
            image = view.distort(image, camera, pose.shift_px)
        if hood is not None:
            alpha, colour = hood
            image = (image * (1.0 - alpha) + colour * alpha + 0.5).clip(0, 255).astype(np.uint8)
        image = light.apply(image, i)
        image = add_noise(image, scenario.noise_sigma, scenario.seed, i)

        objects = []
        for state in states:
            d = drawn.get(state.spec.track_id)
            visible = d is not None and d.visible_fraction >= MIN_VISIBLE_FRACTION
            obj = object_truth(state, scenario, cam, visible, pose.ego)
            if obj is not None:
                objects.append(obj)
        lanes, lane_offsets = lane_boundaries(scenario, cam, pose.ego)
        truth = GroundTruth(
            frame_index=i,
            timestamp_ns=scenario.timestamp_ns(i),
            objects=objects,
            lanes=lanes,
            vanishing_point=vanishing_point(cam, pose.ego.heading_rad),
            shake_offset=pose.shake_offset_px,
            weather=scenario.weather,
            collision_frame=collision,
            pitch_rad=pose.pitch_rad,
            lane_offsets_m=lane_offsets,
        )
        yield SynthFrame(i, truth.timestamp_ns, image, truth)
