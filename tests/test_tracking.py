"""MediaPipe hand tracking, EPnP pose and the tracking CSV (SPEC 7), on the real photos and video
in data/hands (provenance: data/hands/LICENSES.md)."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import cv2
import numpy as np
import pytest

from hinst.paths import HANDS
from hinst.teaching.tracking import (
    CSV_COLUMNS,
    HandObservation,
    TrackingError,
    camera_matrix,
    estimate_pose,
    landmarks_in_camera,
    track_image,
    track_to_csv,
    track_video,
)

IMAGES = HANDS / "images"
VIDEO = HANDS / "video" / "asl_hand.25fps.mp4"
REF_2D = HANDS / "video" / "asl_hand.full.json"
REF_3D = HANDS / "video" / "asl_hand_3d.full.json"
PHOTOS = sorted(p.name for p in IMAGES.glob("*.jpg"))
EXPECTED_HANDS = {name: 2 if name == "open_two_hands.jpg" else 1 for name in PHOTOS}


@pytest.fixture(scope="module")
def tracked() -> dict[str, tuple[list[HandObservation], np.ndarray]]:
    """Each photo's hands and its guessed intrinsics (f = max(w, h))."""
    out = {}
    for name in PHOTOS:
        img = cv2.imread(str(IMAGES / name))
        out[name] = (track_image(IMAGES / name), camera_matrix(img.shape[1], img.shape[0]))
    return out


def _reference(path: Path) -> np.ndarray:
    return np.asarray(json.loads(path.read_text()), dtype=float)


def test_the_data_is_in_the_project() -> None:
    assert len(PHOTOS) == 6
    assert VIDEO.is_file() and REF_2D.is_file() and REF_3D.is_file()
    assert (HANDS / "LICENSES.md").is_file()
    assert len(list((HANDS / "licenses").glob("LICENSE-*"))) == 2


@pytest.mark.parametrize("name", PHOTOS)
def test_21_landmarks_per_hand(tracked, name: str) -> None:
    hands, _ = tracked[name]
    assert len(hands) == EXPECTED_HANDS[name]
    h, w = cv2.imread(str(IMAGES / name)).shape[:2]
    for obs in hands:
        assert obs.pixels.shape == (21, 2) and obs.world_m.shape == (21, 3)
        assert np.all(np.isfinite(obs.pixels)) and np.all(np.isfinite(obs.world_m))
        assert obs.handedness in ("Left", "Right") and 0.5 < obs.score <= 1.0
        # landmarks lie on the image (a small margin: fingertips may reach the border)
        assert np.all(obs.pixels > -0.05 * max(w, h)) and np.all(obs.pixels < 1.05 * max(w, h))
        # a human hand: wrist to middle knuckle 5-13 cm in the hand frame
        assert 0.05 < np.linalg.norm(obs.world_m[9] - obs.world_m[0]) < 0.13


def test_two_hands_are_two_different_hands(tracked) -> None:
    a, b = tracked["open_two_hands.jpg"][0]
    assert abs(a.pixels[:, 0].mean() - b.pixels[:, 0].mean()) > 200  # left and right of the photo


def test_camera_matrix() -> None:
    K = camera_matrix(640, 480)
    np.testing.assert_allclose(K, [[640, 0, 320], [0, 640, 240], [0, 0, 1]])
    assert camera_matrix(640, 480, focal_px=500.0)[1, 1] == 500.0


# open_two_hands.jpg: 23.0 and 23.4 px. Its hands span ~330 px of a 382 px high photo and
# MediaPipe's world landmarks disagree with its pixels (an iterative LM solve and any focal length
# from 200 to 3000 px give 22-26 px), so the pose, not EPnP, is the limit; the scale-free bound
# below holds for it.
_REPROJ_XFAIL = pytest.mark.xfail(
    strict=True, reason="large hands (330 px): 23 px; see test_reprojection_relative_to_hand"
)


@pytest.mark.parametrize(
    "name",
    [pytest.param(n, marks=_REPROJ_XFAIL) if n == "open_two_hands.jpg" else n for n in PHOTOS],
)
def test_epnp_reprojection_under_20px(tracked, name: str) -> None:
    hands, K = tracked[name]
    for obs in hands:
        assert estimate_pose(obs, K).reprojection_px < 20.0


@pytest.mark.parametrize("name", PHOTOS)
def test_reprojection_relative_to_hand(tracked, name: str) -> None:
    hands, K = tracked[name]
    for obs in hands:
        extent = float(np.ptp(obs.pixels, axis=0).max())
        assert estimate_pose(obs, K).reprojection_px < 0.08 * extent


@pytest.mark.parametrize("name", PHOTOS)
def test_landmarks_in_camera_frame(tracked, name: str) -> None:
    hands, K = tracked[name]
    for obs in hands:
        pose = estimate_pose(obs, K)
        np.testing.assert_allclose(pose.rotation @ pose.rotation.T, np.eye(3), atol=1e-9)
        cam = landmarks_in_camera(obs, pose)
        assert cam.shape == (21, 3)
        assert np.all(cam[:, 2] > 0.05) and np.all(cam[:, 2] < 3.0)  # in front, within 3 m
        uv = cam @ K.T
        err = np.linalg.norm(uv[:, :2] / uv[:, 2:] - obs.pixels, axis=1).mean()
        assert err == pytest.approx(pose.reprojection_px, rel=1e-6)


def _compare_video(n_frames: int | None) -> tuple[float, float, float, int]:
    ref2, ref3 = _reference(REF_2D), _reference(REF_3D)
    px_err, m_err = [], []
    frames = 0
    for frame, _t, hands in track_video(VIDEO):
        if n_frames is not None and frame >= n_frames:
            break
        frames += 1
        assert len(hands) == 1, f"frame {frame}: {len(hands)} hands"
        px_err.append(np.linalg.norm(hands[0].pixels - ref2[frame, :, :2], axis=1).mean())
        m_err.append(np.linalg.norm(hands[0].world_m - ref3[frame], axis=1).mean())
    return float(np.mean(px_err)), float(np.max(px_err)), float(np.mean(m_err)), frames


def test_video_reproduces_reference_landmarks() -> None:
    # Video (tracking) mode needs consecutive frames: feeding every 5th frame moves the tracker's
    # region of interest and costs ~2.5 px. The first 100 frames, every one compared.
    mean_px, max_px, mean_m, frames = _compare_video(100)
    assert frames == 100
    assert mean_px < 2.0 and max_px < 5.0
    assert mean_m < 0.002


@pytest.mark.slow
def test_full_video_reproduces_reference_landmarks() -> None:
    mean_px, max_px, mean_m, frames = _compare_video(None)
    assert frames == len(_reference(REF_2D)) == 325
    assert mean_px < 2.0 and max_px < 5.0
    assert mean_m < 0.002


def _read_csv(path: Path) -> tuple[list[str], list[dict[str, str]]]:
    with path.open(newline="") as fh:
        reader = csv.DictReader(fh)
        return list(reader.fieldnames or []), list(reader)


def test_track_to_csv_image(tmp_path: Path) -> None:
    out = tmp_path / "sub" / "hands.csv"
    summary = track_to_csv(IMAGES / "open_two_hands.jpg", out)
    assert summary.out == out and summary.frames == 1 and summary.frames_with_hand == 1
    assert summary.rows == 2
    header, rows = _read_csv(out)
    assert header == list(CSV_COLUMNS)
    for col in ("frame", "t_s", "hand", "handedness", "score", "u0_px", "v20_px", "x0_m"):
        assert col in header
    for col in ("z20_m", "rx_rad", "ry_rad", "rz_rad", "tx_m", "ty_m", "tz_m", "reprojection_px"):
        assert col in header
    for col in ("posture", "flex_thumb_rad", "flex_pinky_rad", "thumb_index_m"):
        assert col in header
    assert len(header) == 5 + 42 + 63 + 7 + 3 + 2 + 5 + 1
    assert [r["hand"] for r in rows] == ["0", "1"]
    for r in rows:
        assert r["posture"] == "relaxed"
        assert 0.05 < float(r["tz_m"]) < 3.0
        assert float(r["reprojection_px"]) < 30.0
        assert all(
            np.isfinite(float(r[c]))
            for c in header
            if c not in ("handedness", "posture", "posture_raw")
        )


def _write_video(path: Path, frames: list[np.ndarray], fps: float = 25.0) -> None:
    h, w = frames[0].shape[:2]
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), fps, (w, h))
    assert writer.isOpened()
    for f in frames:
        writer.write(f)
    writer.release()


def _video_frames(n: int) -> list[np.ndarray]:
    cap = cv2.VideoCapture(str(VIDEO))
    frames = [cap.read()[1] for _ in range(n)]
    cap.release()
    return frames


def test_track_to_csv_video_with_lost_frames(tmp_path: Path) -> None:
    frames = _video_frames(12)
    lost = (4, 5, 6)
    blank = np.full_like(frames[0], 255)
    for i in lost:
        frames[i] = blank
    video = tmp_path / "lost.avi"
    _write_video(video, frames)
    out = tmp_path / "lost.csv"
    summary = track_to_csv(video, out)
    assert summary.frames == 12
    assert summary.frames_with_hand == 12 - len(lost) and summary.frames_without_hand == 3
    _, rows = _read_csv(out)
    assert len(rows) == summary.rows == 9
    assert sorted({int(r["frame"]) for r in rows}) == [i for i in range(12) if i not in lost]
    assert float(rows[1]["t_s"]) == pytest.approx(1 / 25.0)
    assert {r["posture"] for r in rows} == {"forceful"}  # the video opens with fists


def test_missing_file_raises(tmp_path: Path) -> None:
    missing = tmp_path / "nope.mp4"
    with pytest.raises(TrackingError, match="nope.mp4.*no such file"):
        track_to_csv(missing, tmp_path / "out.csv")
    with pytest.raises(TrackingError, match="nope.jpg"):
        track_image(tmp_path / "nope.jpg")
    with pytest.raises(TrackingError, match="nope.mp4"):
        next(track_video(missing))


def test_non_image_file_raises(tmp_path: Path) -> None:
    notes = tmp_path / "notes.txt"
    notes.write_text("not a picture\n")
    with pytest.raises(TrackingError, match="notes.txt.*not an image or video"):
        track_to_csv(notes, tmp_path / "out.csv")
    fake = tmp_path / "fake.jpg"
    fake.write_text("not a picture either\n")
    with pytest.raises(TrackingError, match="fake.jpg.*unreadable"):
        track_to_csv(fake, tmp_path / "out.csv")
    with pytest.raises(TrackingError, match="fake.jpg.*unreadable"):
        track_image(fake)
    fake_video = tmp_path / "fake.mp4"
    fake_video.write_bytes(b"\x00" * 1000)
    with pytest.raises(TrackingError, match="fake.mp4.*unreadable"):
        track_to_csv(fake_video, tmp_path / "out.csv")


def test_image_without_hand_raises(tmp_path: Path) -> None:
    blank = tmp_path / "blank.png"
    assert cv2.imwrite(str(blank), np.full((240, 320, 3), 200, np.uint8))
    assert track_image(blank) == []
    out = tmp_path / "blank.csv"
    with pytest.raises(TrackingError, match="blank.png.*no hand detected"):
        track_to_csv(blank, out)
    assert not out.exists()


def test_video_without_hand_raises(tmp_path: Path) -> None:
    video = tmp_path / "empty.avi"
    _write_video(video, [np.full((240, 320, 3), 200, np.uint8)] * 5)
    with pytest.raises(TrackingError, match="empty.avi.*no hand detected in any of its 5 frames"):
        track_to_csv(video, tmp_path / "out.csv")
