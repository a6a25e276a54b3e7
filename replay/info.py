"""``replay info RECORDING``: what a recording holds, as ``mcap info`` or ``ros2 bag info`` say it,
plus what the replay will use: the camera topic, frame size, camera model and where it came
from, ground truth, and any damage met while opening it."""

from __future__ import annotations

import math

from replay.frames import Recording
from stages.camera import CameraModel


def _rate(rate_hz: float | None) -> str:
    return f"{rate_hz:.2f} Hz" if rate_hz is not None and math.isfinite(rate_hz) else "-"


def camera_text(camera: CameraModel) -> str:
    distortion = camera.distortion_model
    if camera.distortion:
        distortion += " (" + ", ".join(f"{k:.4g}" for k in camera.distortion) + ")"
    return (
        f"fx {camera.fx:.1f}, fy {camera.fy:.1f}, cx {camera.cx:.1f}, cy {camera.cy:.1f}; "
        f"distortion {distortion}; {camera.facing}-facing, {camera.mounting_height_m:.2f} m high, "
        f"pitch {math.degrees(camera.pitch_rad):.2f} deg"
    )


def describe(recording: Recording) -> str:
    """A few aligned lines and a topic table."""
    camera = recording.camera
    frames = str(recording.frame_count) if recording.frame_count is not None else "unknown"
    duration = f"{recording.duration_s:.3f} s" if recording.duration_s else "-"
    lines = [
        ("path", str(recording.path)),
        ("format", recording.format_name),
        ("duration", duration),
        ("camera topic", recording.image_topic or "- (one camera)"),
        ("frames", f"{frames} at {recording.fps:.2f} fps"),
        ("frame size", f"{camera.width}x{camera.height}"),
        ("camera model", camera_text(camera)),
        ("camera from", recording.camera_source),
        ("estimated", ", ".join(camera.estimated) or "none (all calibrated)"),
        ("ground truth", "yes (/ground_truth)" if recording.has_ground_truth else "no"),
        ("damage", "; ".join(recording.problems.messages) or "none found"),
    ]
    width = max(len(k) for k, _ in lines)
    out = [f"{k + ':':<{width + 1}} {v}" for k, v in lines]
    if recording.topics:
        rows = [("topic", "schema", "messages", "rate")]
        rows += [
            (
                t.topic,
                t.schema,
                str(t.message_count) if t.message_count is not None else "?",
                _rate(t.rate_hz),
            )
            for t in recording.topics
        ]
        widths = [max(len(r[i]) for r in rows) for i in range(4)]
        out.append(f"topics ({len(recording.topics)}):")
        for row in rows:
            out.append("  " + "  ".join(cell.ljust(w) for cell, w in zip(row, widths, strict=True)).rstrip())
    return "\n".join(out)
