"""Take the README's screenshots with the real Rerun viewer, headless, at 1920x1080.

    python scripts/screenshots.py [-o docs/screenshots] [--only seed000 ...]

Per stack, its bundled A/B run on a drive with ground truth, shot on a frame chosen from that
truth: seed 000 (original vs improved) 5 and 60 frames before the collision of synth_approach;
seed 001 (bsd_baseline vs bsd_proposed) when a car overtaking on synth_bsd_highway is first
under the warning's t_C threshold. Each run replays only up to its frame. Prints every view with
what it failed to show (its reports, the views in background tabs included); exits 1 if any view
reports something or is hidden.
Needs Vulkan (Debian: mesa-vulkan-drivers).
"""

from __future__ import annotations

import argparse
import os
import socket
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from functools import partial
from pathlib import Path
from typing import Any

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from replay.cli import main as replay_main  # noqa: E402
from replay.readers import open_recording  # noqa: E402

# The seed-000 shots: a few frames before the collision (the lead car fills the frame, both variants
# warn) and two seconds earlier (improved warns on the car's growth, the original is silent).
BEFORE_COLLISION = (5, 60)
# seed 001's t_C warning threshold Tt1 (replay/variants/bsd_*.toml, ISO 17387): the shot is on the
# first frame an overtaking car is under it.
WARN_TTC_S = 1.5
JPEG_QUALITY = 88


def collision_frame(drive: Path, before: int) -> int:
    """``before`` frames before the drive's true collision frame (from its ground truth)."""
    for frame in open_recording(drive).frames():
        if frame.ground_truth is not None and frame.ground_truth.collision_frame is not None:
            return frame.ground_truth.collision_frame - before
    raise SystemExit(f"{drive.name}: the ground truth has no collision")


def closing_frame(drive: Path) -> int:
    """The first frame a visible object's true time to collision is under WARN_TTC_S."""
    for frame in open_recording(drive).frames():
        truth = frame.ground_truth
        if truth is not None and any(
            o.visible and o.ttc_s is not None and 0 < o.ttc_s < WARN_TTC_S for o in truth.objects
        ):
            return frame.index
    raise SystemExit(f"{drive.name}: no object closes to t_C < {WARN_TTC_S} s")


def holding_frame(drive: Path) -> int:
    """A second into a car's hold alongside: the first frame a visible vehicle in the next lane
    is within 4 m and keeps the ego's speed, plus 30 frames."""
    for frame in open_recording(drive).frames():
        truth = frame.ground_truth
        if truth is not None and any(
            o.visible and abs(o.lane) == 1 and o.distance_m <= 4.0 and abs(o.closing_mps) < 0.1
            for o in truth.objects
        ):
            return frame.index + 30
    raise SystemExit(f"{drive.name}: no car holds alongside")


@dataclass(frozen=True)
class Shot:
    name: str  # the file is <name>.png (or .jpg)
    drive: str
    variants: tuple[str, ...]
    frame: Callable[[Path], int]
    tab: str | None = None  # the view (by name) to bring to the front of its tab group


SHOTS = [
    *[
        Shot(
            f"seed000_approach_ab_{n}_before",
            "synth_approach.mcap",
            ("original", "improved"),
            partial(collision_frame, before=n),
        )
        for n in BEFORE_COLLISION
    ],
    # Issue 31: improved beside improved_ttc, the most urgent threat's TTC, band and threshold in front.
    Shot(
        "seed000_approach_ttc",
        "synth_approach.mcap",
        ("improved", "improved_ttc"),
        partial(collision_frame, before=60),
        tab="Most urgent threat: TTC, one standard error either side, and the threshold (s)",
    ),
    Shot("seed001_bsd_highway_ab", "synth_bsd_highway.mcap", ("bsd_baseline", "bsd_proposed"), closing_frame),
    # A car holding the ego's speed in the blind spot: warned by the zone's presence rule.
    Shot(
        "seed001_bsd_alongside_ab",
        "synth_bsd_alongside.mcap",
        ("bsd_baseline", "bsd_proposed"),
        holding_frame,
    ),
    # The held VP pitch against the horizon-band registration: the pitch plots against the truth.
    Shot(
        "seed001_bsd_highway_registration",
        "synth_bsd_highway.mcap",
        ("bsd_proposed", "bsd_registration"),
        closing_frame,
        tab="Pitch theta_n vs true pitch (deg)",
    ),
    # Seed 002 on the real Udacity clip: two cars ahead, no truth (frame 30 of 38).
    Shot(
        "seed002_udacity_vehdet_ab",
        "udacity_vehdet_test_video.mcap",
        ("vj_passive", "vj_active"),
        lambda _: 30,
    ),
]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def save_small(png: bytes, stem: Path) -> Path:
    """The screenshot as a 256-colour PNG (crisp text, about 250 kB) where Pillow is installed,
    else as a JPEG: a full 1920x1080 PNG is over 1 MB."""
    try:
        from PIL import Image
    except ImportError:
        image = cv2.imdecode(np.frombuffer(png, np.uint8), cv2.IMREAD_COLOR)
        path = stem.with_suffix(".jpg")
        cv2.imwrite(str(path), image, [cv2.IMWRITE_JPEG_QUALITY, JPEG_QUALITY])
        return path
    import io

    image = Image.open(io.BytesIO(png)).convert("RGB")
    path = stem.with_suffix(".png")
    # No dithering: it would speckle the flat UI and the plots' lines.
    image.quantize(colors=256, method=Image.Quantize.FASTOCTREE, dither=Image.Dither.NONE).save(
        path, optimize=True
    )
    return path


def bring_to_front(viewer: Any, name: str) -> None:
    """Make the view called ``name`` the active tab of the tab group holding it."""
    blueprint = viewer.get_blueprint(of="recording").blueprint
    views = [
        path.lstrip("/")
        for path, archetypes in blueprint.items()
        if archetypes.get("ViewBlueprint", {}).get("display_name") == name
    ]
    if not views:
        raise SystemExit(f"no view named {name!r} in the blueprint")
    for archetypes in blueprint.values():
        container = archetypes.get("ContainerBlueprint", {})
        if container.get("container_kind") == "Tabs" and views[0] in map(str, container.get("contents", [])):
            container["active_tab"] = views[0]
    viewer.set_blueprint(blueprint, of="recording")


def shoot(shot: Shot, output: Path, workdir: Path, settle: float) -> bool:
    """Replay, open in a fresh headless viewer, seek, screenshot. True when every view is healthy."""
    from rerun.experimental import ViewerClient

    drive = ROOT / "recordings" / shot.drive
    frame = shot.frame(drive)
    rrd = workdir / f"{shot.name}.rrd"
    argv = ["run", str(drive), "--frames", f"0:{frame + 1}", "-o", str(rrd), "--no-progress"]
    for variant in shot.variants:
        argv += ["--variant", variant]
    if replay_main(argv) != 0:
        raise SystemExit(f"replay failed for {shot.name}")
    # A fresh viewer per shot: a viewer keeps the first blueprint it saw for an application id.
    viewer = ViewerClient.spawn(headless=True, port=free_port(), hide_welcome_screen=True)
    try:
        viewer.open(str(rrd.resolve()))
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            state = viewer.get_state()
            if not state.loading and state.views:
                break
            time.sleep(0.25)
        viewer.set_time("frame", sequence=frame, play_state="paused")
        if shot.tab:
            bring_to_front(viewer, shot.tab)
        time.sleep(settle)  # the images decode and the views fill in over a few painted frames
        path = save_small(viewer.take_screenshot(), output / shot.name)
        # A view in a tab behind another is never drawn and cannot report: lay the tabs out as
        # grids, paint once, then read every view's reports.
        blueprint = viewer.get_blueprint(of="recording").blueprint
        for archetypes in blueprint.values():
            container = archetypes.get("ContainerBlueprint", {})
            if container.get("container_kind") == "Tabs":
                container["container_kind"] = "Grid"
        viewer.set_blueprint(blueprint, of="recording")
        viewer.take_screenshot()
        healthy = True
        for view in sorted(viewer.get_state().views, key=lambda v: v.name):
            print(
                f"{shot.name} frame {frame}: {view.name!r:58} visible={view.visible} reports={view.reports}"
            )
            healthy &= view.visible and not view.reports
        shown = path.relative_to(ROOT) if path.is_relative_to(ROOT) else path
        print(f"wrote {shown} ({path.stat().st_size // 1024} kB)")
        return healthy
    finally:
        viewer.quit()


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("-o", "--output", type=Path, default=ROOT / "docs" / "screenshots")
    parser.add_argument("--only", action="append", default=[], help="shots whose name starts with this")
    parser.add_argument("--settle", type=float, default=3.0, help="seconds to wait after seeking")
    args = parser.parse_args()
    os.environ["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}"
    args.output.mkdir(parents=True, exist_ok=True)
    shots = [s for s in SHOTS if not args.only or any(s.name.startswith(o) for o in args.only)]
    with tempfile.TemporaryDirectory() as workdir:
        healthy = [shoot(shot, args.output.resolve(), Path(workdir), args.settle) for shot in shots]
    return 0 if all(healthy) else 1


if __name__ == "__main__":
    sys.exit(main())
