"""BEV videos of an episode: coloured channels, predicted waypoints, command phrase and speed.

Frames are dicts ``{"bev": (C, 96, 96) uint8 (C = 10 for ``nav``), "command": int, "speed": float [m/s],
"path": (20, 2) ego-frame waypoints [m] or None, "t": float [s]}``. Ego frame -> pixel:
row = 84 - x / 0.5, col = 48 - y / 0.5 (rows up = forward), then scaled with the image.
Written as WebM (VP8, cv2 ``VP80``), which browsers play in the HTML report's ``<video>``
(Chromium rejects MPEG-4 Part 2 ``mp4v``); when no VP8 encoder is available, as mp4 (``mp4v``,
plays in desktop players), and when that fails too, as a GIF (Pillow).
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator, Sequence
from pathlib import Path

import numpy as np

from lcs_sumo.core.commands import PHRASES, Command
from lcs_sumo.core.errors import MetricInputError
from lcs_sumo.observe.bev_spec import BEV_CHANNELS, OBSERVATION_PRESETS

BEV_HW = (96, 96)
EGO_ROW, EGO_COL, M_PER_PX = 84, 48, 0.5
#: RGB per BEV channel name; a frame is painted in its channel order (later ones on top).
NAME_RGB: dict[str, tuple[int, int, int]] = {
    "drivable": (55, 55, 55),
    "lane_lines": (170, 170, 170),
    "lanes_ego_dir": (75, 85, 110),
    "vehicles": (40, 120, 255),
    "motion": (120, 220, 255),
    "pedestrians": (255, 60, 220),
    "tl_red": (230, 30, 30),
    "tl_yellow": (250, 200, 0),
    "tl_green": (30, 200, 60),
    "ego": (255, 255, 255),
    "route": (140, 90, 40),
}
#: The colours of the 8-channel "v1" raster, in its channel order.
CHANNEL_RGB: tuple[tuple[int, int, int], ...] = tuple(NAME_RGB[n] for n in BEV_CHANNELS)
BANNER_PX = 40


def frame_channels(frame: dict, n_channels: int) -> tuple[str, ...]:
    """The channel names of a frame's BEV: its own ``channels`` entry, else the one preset
    (lcs_sumo.observe.bev.OBSERVATION_PRESETS) with that many channels."""
    names = frame.get("channels")
    if names is not None:
        names = tuple(str(n) for n in names)
    else:
        names = next((v for v in OBSERVATION_PRESETS.values() if len(v) == n_channels), None)
    if names is None or len(names) != n_channels or any(n not in NAME_RGB for n in names):
        raise MetricInputError(f"expected a BEV whose {n_channels} channels are known "
                               f"({', '.join(NAME_RGB)}), got {names}")
    return names


def ego_to_pixel(path_m: np.ndarray, scale: int = 3) -> np.ndarray:
    """(N, 2) ego-frame points [m] -> (N, 2) (col, row) pixel centres in the scaled image."""
    p = np.asarray(path_m, dtype=float)
    row = EGO_ROW - p[:, 0] / M_PER_PX
    col = EGO_COL - p[:, 1] / M_PER_PX
    return np.stack([(col + 0.5) * scale, (row + 0.5) * scale], axis=1)


def compose_frame(frame: dict, scale: int = 3) -> np.ndarray:
    """One RGB image (96*scale + banner, 96*scale, 3) uint8 for a frame dict."""
    import cv2

    bev = np.asarray(frame.get("bev"))
    if bev.ndim != 3 or bev.shape[1:] != BEV_HW:
        raise MetricInputError(f"expected a BEV of shape (C, {BEV_HW[0]}, {BEV_HW[1]}), got "
                               f"{bev.shape}")
    img = np.zeros((*BEV_HW, 3), dtype=np.uint8)
    for k, name in enumerate(frame_channels(frame, bev.shape[0])):
        img[bev[k] != 0] = NAME_RGB[name]
    img = cv2.resize(img, (BEV_HW[1] * scale, BEV_HW[0] * scale), interpolation=cv2.INTER_NEAREST)
    path = frame.get("path", frame.get("path_m"))  # the episode loop's frames say path_m
    if path is not None:
        pts = ego_to_pixel(np.asarray(path)[:, :2], scale)
        pts = np.round(pts).astype(np.int32)
        cv2.polylines(img, [pts.reshape(-1, 1, 2)], False, (255, 140, 0), 1, cv2.LINE_AA)
        for c, r in pts:
            cv2.circle(img, (int(c), int(r)), 2, (255, 140, 0), -1, cv2.LINE_AA)
    banner = np.zeros((BANNER_PX, img.shape[1], 3), dtype=np.uint8)
    try:
        phrase = PHRASES[Command(int(frame.get("command", 0)))] or "(no command)"
    except ValueError:
        phrase = f"command {frame.get('command')}"
    speed = float(frame.get("speed", frame.get("speed_mps", float("nan"))))
    cv2.putText(banner, phrase, (4, 15), cv2.FONT_HERSHEY_SIMPLEX, 0.42, (255, 255, 255), 1, cv2.LINE_AA)
    cv2.putText(banner, f"{speed:.1f} m/s  t={float(frame.get('t', 0.0)):.2f} s", (4, 33),
                cv2.FONT_HERSHEY_SIMPLEX, 0.42, (200, 200, 200), 1, cv2.LINE_AA)
    return np.concatenate([img, banner], axis=0)


#: (fourcc, suffix) tried in order: browser-playable VP8 WebM first, then mp4v mp4.
CONTAINERS: tuple[tuple[str, str], ...] = (("VP80", ".webm"), ("mp4v", ".mp4"))


@contextlib.contextmanager
def _stderr_silenced() -> Iterator[None]:
    """FFmpeg's writer prints a harmless 'tag VP80 is not supported ... fallback' line to fd 2
    on every WebM open; hide it so failure videos do not flood the run's console."""
    try:
        saved = os.dup(2)
    except OSError:
        yield
        return
    try:
        with open(os.devnull, "wb") as null:
            os.dup2(null.fileno(), 2)
            yield
    finally:
        os.dup2(saved, 2)
        os.close(saved)


def _write_cv2(images: list[np.ndarray], out: Path, fourcc: str, fps: float) -> bool:
    import cv2

    h, w = images[0].shape[:2]
    with _stderr_silenced():
        writer = cv2.VideoWriter(str(out), cv2.VideoWriter_fourcc(*fourcc), float(fps), (w, h))
    if not writer.isOpened():
        return False
    try:
        for im in images:
            writer.write(cv2.cvtColor(im, cv2.COLOR_RGB2BGR))
    finally:
        writer.release()
    if out.is_file() and out.stat().st_size > 0:  # (decoding it back doubled the cost)
        return True
    out.unlink(missing_ok=True)  # the next container must not sit beside an empty file
    return False


def _write_gif(images: list[np.ndarray], out: Path, fps: float) -> None:
    from PIL import Image

    frames = [Image.fromarray(im) for im in images]
    frames[0].save(out, save_all=True, append_images=frames[1:], duration=int(1000 / fps), loop=0)


def write_video(frames: Sequence[dict], out_path, fps: float = 20.0, scale: int = 3) -> Path:
    """Write the frames as WebM (mp4, then GIF fallback; same stem, the suffix given is
    replaced unless it is ``.gif``); returns the path actually written."""
    if len(frames) == 0:
        raise MetricInputError("expected at least one frame, got 0")
    if not fps > 0:
        raise MetricInputError(f"expected fps > 0, got {fps}")
    images = [compose_frame(f, scale) for f in frames]
    out = Path(out_path)
    out.parent.mkdir(parents=True, exist_ok=True)
    if out.suffix.lower() != ".gif":
        for fourcc, suffix in CONTAINERS:
            if _write_cv2(images, out.with_suffix(suffix), fourcc, fps):
                return out.with_suffix(suffix)
    gif = out.with_suffix(".gif")
    _write_gif(images, gif, fps)
    return gif


def video_frame_count(path) -> int:
    """Frames cv2 can decode from a video file (0 when unreadable)."""
    import cv2

    cap = cv2.VideoCapture(str(path))
    n = 0
    try:
        while cap.isOpened():
            ok, _ = cap.read()
            if not ok:
                break
            n += 1
    finally:
        cap.release()
    return n
