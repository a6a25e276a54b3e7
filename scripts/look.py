"""Open an .rrd in the real Rerun viewer, headless, seek to frames and save screenshots.

    python scripts/look.py RUN.rrd --frame 120 [--frame 200 ...] [-o DIR]

Prints every view of the blueprint (those in background tabs too) with its visibility and what it
failed to show (its reports), then writes DIR/<stem>_<frame>.png. Needs Vulkan (Debian:
mesa-vulkan-drivers).
"""

from __future__ import annotations

import argparse
import copy
import os
import sys
import time
from pathlib import Path


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("rrd", type=Path)
    parser.add_argument("--frame", type=int, action="append", default=[])
    parser.add_argument("-o", "--output", type=Path, default=Path("out/screenshots"))
    parser.add_argument("--port", type=int, default=9877)
    parser.add_argument("--settle", type=float, default=5.0, help="seconds to wait after loading")
    args = parser.parse_args()
    os.environ["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}"
    from rerun.experimental import ViewerClient

    viewer = ViewerClient.spawn(headless=True, port=args.port, hide_welcome_screen=True)
    try:
        viewer.open(str(args.rrd.resolve()))
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            state = viewer.get_state()
            if not state.loading and state.views:
                break
            time.sleep(0.25)
        time.sleep(args.settle)  # the views fill in a moment after loading reports done
        args.output.mkdir(parents=True, exist_ok=True)
        layout = viewer.get_blueprint(of="recording").blueprint
        # A view in a tab behind another is never drawn and cannot report: the same layout with
        # its tabs as grids shows every view at once.
        grids = copy.deepcopy(layout)
        for archetypes in grids.values():
            container = archetypes.get("ContainerBlueprint", {})
            if container.get("container_kind") == "Tabs":
                container["container_kind"] = "Grid"
        for frame in args.frame or [0]:
            viewer.set_time("frame", sequence=frame, play_state="paused")
            time.sleep(1.0)
            path = (args.output / f"{args.rrd.stem}_{frame}.png").resolve()
            viewer.save_screenshot(str(path))
            viewer.set_blueprint(grids, of="recording")
            viewer.take_screenshot()
            for view in viewer.get_state().views:
                print(f"{frame:5d} {view.name!r:60} visible={view.visible} reports={view.reports}")
            viewer.set_blueprint(layout, of="recording")
            print(f"wrote {path}")
    finally:
        viewer.quit()
    return 0


if __name__ == "__main__":
    sys.exit(main())
