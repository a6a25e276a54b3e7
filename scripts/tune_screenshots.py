"""The README's tune-loop screenshots, from the real Rerun viewer, headless, at 1920x1080.

    python scripts/tune_screenshots.py [-o docs/screenshots]

Step 1: `replay tune` has run the improved variant once on frames 60:163 of synth_approach (the
lead car's collision is frame 163). Step 2: the user saved the file with the warning's
persistence T_seconds raised from 0.2 to 0.6 s; the slice re-ran beside the first as improved-2.
Both shot on frame 100, where the first run warns and the second does not yet.
Needs Vulkan (Debian: mesa-vulkan-drivers).
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from replay.readers import open_recording  # noqa: E402
from replay.tune import Tuner  # noqa: E402
from scripts.screenshots import free_port, save_small  # noqa: E402

FRAMES = (60, 163)
SHOT_FRAME = 100
CHANGE = ("T_seconds = 0.2", "T_seconds = 0.6")


def _tune_rrd(workdir: Path, saves: int) -> Path:
    variant = workdir / f"improved_{saves}.toml"
    text = (ROOT / "replay" / "variants" / "improved.toml").read_text()
    assert CHANGE[0] in text, "improved.toml no longer has the value this script changes"
    variant.write_text(text)
    rrd = workdir / f"tune_{saves + 1}.rrd"
    tuner = Tuner(open_recording(ROOT / "recordings" / "synth_approach.mcap"), variant, rrd, *FRAMES)
    tuner.first_run()
    if saves:
        variant.write_text(text.replace(*CHANGE))
        tuner.try_save(time.time())
    tuner.close()
    return rrd


def _shoot(rrd: Path, stem: Path) -> Path:
    from rerun.experimental import ViewerClient

    viewer = ViewerClient.spawn(headless=True, port=free_port(), hide_welcome_screen=True)
    try:
        viewer.open(str(rrd.resolve()))
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and (viewer.get_state().loading or not viewer.get_state().views):
            time.sleep(0.25)
        viewer.set_time("frame", sequence=SHOT_FRAME, play_state="paused")
        time.sleep(4.0)
        bad = [v.name for v in viewer.get_state().views if v.reports or not v.visible]
        if bad:
            raise SystemExit(f"{rrd.name}: views not healthy: {bad}")
        return save_small(viewer.take_screenshot(), stem)
    finally:
        viewer.quit()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("-o", "--output", type=Path, default=ROOT / "docs" / "screenshots")
    args = parser.parse_args()
    os.environ["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), os.environ.get("PATH", "")])
    args.output.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        for saves in (0, 1):
            path = _shoot(_tune_rrd(Path(tmp), saves), args.output / f"tune_step{saves + 1}")
            print(f"wrote {path.relative_to(ROOT) if path.is_relative_to(ROOT) else path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
