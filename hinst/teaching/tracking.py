"""Hand tracking from a 2-D RGB camera (SPEC 7; paper: Visual Guidance and Self-Adaptation, Fig. 5).

MediaPipe Hands gives, for every detected hand, 21 key points as pixel coordinates and as 3-D
coordinates in metres in the hand's own frame (``multi_hand_world_landmarks``, origin near the
hand's centre). EPnP between the two (``cv2.solvePnP(..., flags=cv2.SOLVEPNP_EPNP)``) gives the
hand-to-camera transform, hence the key points in the camera frame. ``HandPipeline`` is the
per-frame stage after the landmarks (pose, 1-euro smoothing, fuzzy posture with hysteresis): real
videos (``track_to_csv``) and synthetic demonstrations (``hinst.teaching.demos``) share it.

MediaPipe is imported lazily (it is slow to import) with its logging turned down. The legacy
``mp.solutions.hands`` API assumes a mirrored selfie image: on an unmirrored photo the anatomical
hand is the opposite of the ``handedness`` label (we report MediaPipe's label unchanged).
"""

from __future__ import annotations

import contextlib
import csv
import math
import os
import sys
import warnings
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from hinst.teaching.intent import (
    FINGER_NAMES,
    N_LANDMARKS,
    HysteresisConfig,
    OneEuroConfig,
    OneEuroFilter,
    Posture,
    PostureClassifier,
    PostureConfig,
    PostureHysteresis,
    hand_features,
)

IMAGE_SUFFIXES = frozenset({".jpg", ".jpeg", ".png", ".bmp", ".tif", ".tiff", ".webp"})
VIDEO_SUFFIXES = frozenset({".mp4", ".avi", ".mov", ".mkv", ".webm", ".m4v", ".mpg", ".mpeg"})
DEFAULT_FPS_HZ = 30.0  # used when a video does not report its frame rate
WRIST = 0


class TrackingError(Exception):
    """A file could not be tracked; the message names the file and the problem."""


@dataclass(frozen=True, eq=False)
class HandObservation:
    """One detected hand in one frame (MediaPipe's output, or a synthetic one shaped like it)."""

    frame: int
    t_s: float
    pixels: np.ndarray  # (21, 2) image coordinates, px
    world_m: np.ndarray  # (21, 3) metres in the hand's own frame
    handedness: str  # MediaPipe's label ("Left" / "Right")
    score: float

    def __post_init__(self) -> None:
        px = np.array(self.pixels, dtype=float)
        w = np.array(self.world_m, dtype=float)
        if px.shape != (N_LANDMARKS, 2) or w.shape != (N_LANDMARKS, 3):
            raise ValueError(
                f"HandObservation needs (21, 2) pixels and (21, 3) world_m, got "
                f"{px.shape} and {w.shape}"
            )
        px.setflags(write=False)
        w.setflags(write=False)
        object.__setattr__(self, "pixels", px)
        object.__setattr__(self, "world_m", w)


# --------------------------------------------------------------------------- MediaPipe


def _mediapipe_hands() -> Any:
    """``mp.solutions.hands``, imported with its log output turned down."""
    os.environ.setdefault("GLOG_minloglevel", "2")
    os.environ.setdefault("TF_CPP_MIN_LOG_LEVEL", "3")
    try:
        from absl import logging as absl_logging

        absl_logging.set_verbosity(absl_logging.ERROR)
    except ImportError:  # pragma: no cover - absl comes with mediapipe
        pass
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        import mediapipe as mp

    return mp.solutions.hands


@contextlib.contextmanager
def _quiet_native_stderr() -> Iterator[None]:
    """Silence the C++ log lines MediaPipe prints while it builds its graph."""
    try:
        fd = sys.stderr.fileno()
    except (AttributeError, OSError, ValueError):
        yield
        return
    sys.stderr.flush()
    saved = os.dup(fd)
    try:
        with open(os.devnull, "w") as devnull:
            os.dup2(devnull.fileno(), fd)
        yield
    finally:
        os.dup2(saved, fd)
        os.close(saved)


class _Detector:
    """A MediaPipe Hands graph with its native start-up log lines silenced.

    The C++ side prints a few lines to stderr while its calculators open (on worker threads,
    after ``Hands()`` returns) and when each model first runs, so stderr is redirected until the
    new graph is idle and around ``process`` until hands have been seen on ``WARM_FRAMES``
    frames.
    """

    WARM_FRAMES = 2

    def __init__(self, static_image_mode: bool, max_hands: int) -> None:
        hands = _mediapipe_hands()
        with _quiet_native_stderr():
            self._hands = hands.Hands(
                static_image_mode=static_image_mode,
                max_num_hands=max_hands,
                model_complexity=1,  # the full model, as the reference landmarks were made with
                min_detection_confidence=0.5,
                min_tracking_confidence=0.5,
            )
            graph = getattr(self._hands, "_graph", None)
            if graph is not None and hasattr(graph, "wait_until_idle"):
                graph.wait_until_idle()
        self._frames_with_hand = 0

    def __enter__(self) -> _Detector:
        return self

    def __exit__(self, *exc: object) -> None:
        self._hands.close()

    def process(self, bgr: np.ndarray) -> Any:
        rgb = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
        warm = self._frames_with_hand >= self.WARM_FRAMES
        with (
            contextlib.nullcontext() if warm else _quiet_native_stderr(),
            warnings.catch_warnings(),
        ):
            # protobuf's SymbolDatabase.GetPrototype deprecation, raised inside mediapipe
            warnings.filterwarnings("ignore", message=".*SymbolDatabase.*", category=UserWarning)
            result = self._hands.process(rgb)
        self._frames_with_hand += bool(result.multi_hand_landmarks)
        return result


def _observations(
    result: Any, width: int, height: int, frame: int, t_s: float
) -> list[HandObservation]:
    if not result.multi_hand_landmarks:
        return []
    out: list[HandObservation] = []
    worlds = result.multi_hand_world_landmarks or []
    labels = result.multi_handedness or []
    for i, lms in enumerate(result.multi_hand_landmarks):
        if i >= len(worlds):
            break
        px = np.array([[lm.x * width, lm.y * height] for lm in lms.landmark])
        wm = np.array([[lm.x, lm.y, lm.z] for lm in worlds[i].landmark])
        label, score = "", math.nan
        if i < len(labels) and labels[i].classification:
            label = labels[i].classification[0].label
            score = float(labels[i].classification[0].score)
        out.append(HandObservation(frame, t_s, px, wm, label, score))
    return out


def _kind(path: Path) -> str:
    """'image' or 'video', or TrackingError naming the file."""
    if not path.exists():
        raise TrackingError(f"{path}: no such file")
    if not path.is_file():
        raise TrackingError(f"{path}: not a file")
    suffix = path.suffix.lower()
    if suffix in IMAGE_SUFFIXES:
        return "image"
    if suffix in VIDEO_SUFFIXES:
        return "video"
    if cv2.imread(str(path)) is not None:
        return "image"
    cap = cv2.VideoCapture(str(path))
    try:
        if cap.isOpened() and cap.read()[0]:
            return "video"
    finally:
        cap.release()
    raise TrackingError(f"{path}: not an image or video that OpenCV can read")


def _read_image(path: Path) -> np.ndarray:
    img = cv2.imread(str(path), cv2.IMREAD_COLOR)
    if img is None:
        raise TrackingError(f"{path}: unreadable, not an image OpenCV can decode")
    return img


def track_image(path: str | Path, max_hands: int = 2) -> list[HandObservation]:
    """All hands in one photo (static image mode); empty if none is found."""
    path = Path(path)
    if not path.exists():
        raise TrackingError(f"{path}: no such file")
    img = _read_image(path)
    h, w = img.shape[:2]
    with _Detector(static_image_mode=True, max_hands=max_hands) as hands:
        return _observations(hands.process(img), w, h, 0, 0.0)


def image_size(path: str | Path) -> tuple[int, int]:
    """(width, height) in px of an image or video."""
    path = Path(path)
    if _kind(path) == "image":
        h, w = _read_image(path).shape[:2]
        return w, h
    cap = cv2.VideoCapture(str(path))
    try:
        w, h = int(cap.get(cv2.CAP_PROP_FRAME_WIDTH)), int(cap.get(cv2.CAP_PROP_FRAME_HEIGHT))
    finally:
        cap.release()
    return w, h


def track_video(
    path: str | Path, max_hands: int = 1, every: int = 1
) -> Iterator[tuple[int, float, list[HandObservation]]]:
    """(frame, t_s, hands) for every ``every``-th frame of a video (video/tracking mode).

    ``hands`` is empty on frames where no hand is found. t_s = frame / fps (30 Hz if the file
    does not say). Skipped frames are not decoded; MediaPipe then tracks across the jump.
    """
    path = Path(path)
    if not path.exists():
        raise TrackingError(f"{path}: no such file")
    if every < 1:
        raise ValueError("every must be >= 1")
    cap = cv2.VideoCapture(str(path))
    try:
        if not cap.isOpened():
            raise TrackingError(f"{path}: unreadable, not a video OpenCV can open")
        fps = cap.get(cv2.CAP_PROP_FPS)
        fps = fps if fps and math.isfinite(fps) and fps > 0 else DEFAULT_FPS_HZ
        with _Detector(static_image_mode=False, max_hands=max_hands) as hands:
            frame = 0
            while True:
                if frame % every:
                    if not cap.grab():
                        break
                    frame += 1
                    continue
                ok, img = cap.read()
                if not ok:
                    if frame == 0:
                        raise TrackingError(f"{path}: unreadable, no frame could be decoded")
                    break
                h, w = img.shape[:2]
                t_s = frame / fps
                yield frame, t_s, _observations(hands.process(img), w, h, frame, t_s)
                frame += 1
    finally:
        cap.release()


# --------------------------------------------------------------------------- EPnP pose


def camera_matrix(width_px: int, height_px: int, focal_px: float | None = None) -> np.ndarray:
    """Pinhole intrinsics K; by default f = max(w, h) px and the principal point at the centre."""
    f = float(max(width_px, height_px) if focal_px is None else focal_px)
    return np.array([[f, 0.0, width_px / 2.0], [0.0, f, height_px / 2.0], [0.0, 0.0, 1.0]])


@dataclass(frozen=True, eq=False)
class PoseEstimate:
    """Hand-to-camera transform: x_cam = rotation @ x_hand + translation_m."""

    rotation: np.ndarray  # (3, 3)
    translation_m: np.ndarray  # (3,)
    reprojection_px: float  # mean distance between the landmarks and their reprojection

    @property
    def rotvec_rad(self) -> np.ndarray:
        return cv2.Rodrigues(self.rotation)[0].reshape(3)


class PoseError(TrackingError):
    """EPnP found no pose for an observation."""


def estimate_pose(obs: HandObservation, K: np.ndarray) -> PoseEstimate:
    """EPnP between the hand-frame landmarks and their pixels (no lens distortion)."""
    world = np.ascontiguousarray(obs.world_m, dtype=np.float64)
    pixels = np.ascontiguousarray(obs.pixels, dtype=np.float64)
    K = np.asarray(K, dtype=np.float64)
    ok, rvec, tvec = cv2.solvePnP(world, pixels, K, None, flags=cv2.SOLVEPNP_EPNP)
    if not ok or not np.all(np.isfinite(rvec)) or not np.all(np.isfinite(tvec)):
        raise PoseError(f"frame {obs.frame}: EPnP found no pose")
    proj, _ = cv2.projectPoints(world, rvec, tvec, K, None)
    err = float(np.linalg.norm(proj.reshape(-1, 2) - pixels, axis=1).mean())
    return PoseEstimate(cv2.Rodrigues(rvec)[0], tvec.reshape(3).astype(float), err)


def landmarks_in_camera(obs: HandObservation, pose: PoseEstimate) -> np.ndarray:
    """(21, 3) key points in the camera frame, metres."""
    return obs.world_m @ pose.rotation.T + pose.translation_m


# --------------------------------------------------------------------------- per-frame pipeline


@dataclass(frozen=True)
class PipelineConfig:
    """Smoothing and intent settings of the per-frame stage after the landmarks."""

    landmark_filter: OneEuroConfig = field(
        default_factory=lambda: OneEuroConfig(min_cutoff_hz=2.0, beta=10.0)
    )
    wrist_filter: OneEuroConfig = field(
        default_factory=lambda: OneEuroConfig(min_cutoff_hz=1.5, beta=40.0)
    )
    posture: PostureConfig = field(default_factory=PostureConfig)
    hysteresis: HysteresisConfig = field(default_factory=HysteresisConfig)


@dataclass(frozen=True, eq=False)
class FrameResult:
    """What the pipeline makes of one observation."""

    observation: HandObservation
    pose: PoseEstimate | None  # None if EPnP failed
    wrist_camera_m: np.ndarray  # (3,) smoothed wrist in the camera frame (NaN without a pose)
    world_m_smoothed: np.ndarray  # (21, 3)
    flexion_rad: np.ndarray  # (5,) thumb..pinky, from the smoothed landmarks
    thumb_index_m: float
    posture_raw: Posture  # this frame's fuzzy class
    posture: Posture  # after hysteresis: the intent
    degrees: dict[Posture, float]

    @property
    def frame(self) -> int:
        return self.observation.frame

    @property
    def t_s(self) -> float:
        return self.observation.t_s


class HandPipeline:
    """Landmarks -> pose, smoothed wrist, posture intent; one instance per tracked hand."""

    def __init__(self, K: np.ndarray, config: PipelineConfig | None = None) -> None:
        self.K = np.asarray(K, dtype=float)
        self.config = config or PipelineConfig()
        self._landmarks = OneEuroFilter(self.config.landmark_filter)
        self._wrist = OneEuroFilter(self.config.wrist_filter)
        self._classifier = PostureClassifier(self.config.posture)
        self._hysteresis = PostureHysteresis(self.config.hysteresis)

    def step(self, obs: HandObservation) -> FrameResult:
        try:
            pose: PoseEstimate | None = estimate_pose(obs, self.K)
        except PoseError:
            pose = None
        if pose is not None:
            wrist = pose.rotation @ obs.world_m[WRIST] + pose.translation_m
            wrist = self._wrist(obs.t_s, wrist)
        else:
            wrist = np.full(3, np.nan)
        world = self._landmarks(obs.t_s, obs.world_m)
        feats = hand_features(world)
        degrees = self._classifier.degrees(feats)
        raw = max(degrees, key=lambda p: degrees[p])
        return FrameResult(
            observation=obs,
            pose=pose,
            wrist_camera_m=wrist,
            world_m_smoothed=world,
            flexion_rad=feats.flexion_rad,
            thumb_index_m=feats.thumb_index_m,
            posture_raw=raw,
            posture=self._hysteresis.update(raw),
            degrees=degrees,
        )


# --------------------------------------------------------------------------- CSV


def _landmark_columns() -> list[str]:
    uv = [f"{a}{i}_px" for i in range(N_LANDMARKS) for a in ("u", "v")]
    xyz = [f"{a}{i}_m" for i in range(N_LANDMARKS) for a in ("x", "y", "z")]
    return uv + xyz


CSV_COLUMNS: tuple[str, ...] = tuple(
    ["frame", "t_s", "hand", "handedness", "score"]
    + _landmark_columns()
    + ["rx_rad", "ry_rad", "rz_rad", "tx_m", "ty_m", "tz_m", "reprojection_px"]
    + ["wrist_cam_x_m", "wrist_cam_y_m", "wrist_cam_z_m"]
    + ["posture", "posture_raw"]
    + [f"flex_{name}_rad" for name in FINGER_NAMES]
    + ["thumb_index_m"]
)


@dataclass(frozen=True)
class TrackSummary:
    """What ``track_to_csv`` did."""

    source: Path
    out: Path
    frames: int  # frames read (1 for an image)
    frames_with_hand: int
    rows: int  # one per detected hand per frame

    @property
    def frames_without_hand(self) -> int:
        return self.frames - self.frames_with_hand


def _fmt(x: float) -> str:
    return "nan" if not math.isfinite(x) else f"{x:.7g}"


def _row(hand: int, r: FrameResult) -> list[str]:
    obs = r.observation
    if r.pose is not None:
        pose = [*r.pose.rotvec_rad, *r.pose.translation_m, r.pose.reprojection_px]
    else:
        pose = [math.nan] * 7
    return [
        str(obs.frame),
        f"{obs.t_s:.6f}",
        str(hand),
        obs.handedness,
        _fmt(obs.score),
        *(_fmt(v) for v in obs.pixels.reshape(-1)),
        *(_fmt(v) for v in obs.world_m.reshape(-1)),
        *(_fmt(float(v)) for v in pose),
        *(_fmt(float(v)) for v in r.wrist_camera_m),
        r.posture.value,
        r.posture_raw.value,
        *(_fmt(float(v)) for v in r.flexion_rad),
        _fmt(r.thumb_index_m),
    ]


def track_to_csv(
    path: str | Path,
    out_csv: str | Path,
    focal_px: float | None = None,
    config: PipelineConfig | None = None,
    max_hands: int | None = None,
) -> TrackSummary:
    """Track an image or a video and write one CSV row per detected hand per frame.

    Columns: ``CSV_COLUMNS``. Frames where the hand is lost have no row (they are counted in the
    summary). Raises TrackingError, naming the file, if it is missing, unreadable, neither image
    nor video, or has no hand in any frame (then no CSV is written).
    """
    path, out_csv = Path(path), Path(out_csv)
    kind = _kind(path)
    w, h = image_size(path)
    K = camera_matrix(w, h, focal_px)
    rows: list[list[str]] = []
    pipelines: dict[int, HandPipeline] = {}
    frames = frames_with_hand = 0
    if kind == "image":
        stream: Any = [(0, 0.0, track_image(path, max_hands=max_hands or 2))]
    else:
        stream = track_video(path, max_hands=max_hands or 1)
    for _frame, _t_s, hands in stream:
        frames += 1
        frames_with_hand += bool(hands)
        for i, obs in enumerate(hands):
            pipe = pipelines.setdefault(i, HandPipeline(K, config))
            rows.append(_row(i, pipe.step(obs)))
    if not rows:
        where = "the image" if kind == "image" else f"any of its {frames} frames"
        raise TrackingError(f"{path}: no hand detected in {where}")
    out_csv.parent.mkdir(parents=True, exist_ok=True)
    with out_csv.open("w", newline="") as fh:
        writer = csv.writer(fh)
        writer.writerow(CSV_COLUMNS)
        writer.writerows(rows)
    return TrackSummary(path, out_csv, frames, frames_with_hand, len(rows))
