"""The shipped cascades on data held apart from training (Narayanan 2013, Table 5-2: TDR, FPR, AFF).

Trained by scripts/train_cascades.py (see its docstring and replay/stacks/cascade/data.py for the
splits); nothing here was used to train, mine or choose a parameter. Real held-out crops: rear on
GTI_Left + CBCL 413-516 + GTI non-vehicles 3101-3900, side on UIUC pos-440..549 + neg-400..499 (dev-only
data: skipped without it). Synthetic: front-camera drives of seed 0 (training used seeds 100, 101).
"""

from __future__ import annotations

import json

import cv2
import pytest

from replay.stacks.cascade import data
from replay.stacks.cascade.evaluate import evaluate
from replay.stacks.cascade.synth_frames import synth_frames
from replay.stacks.cascade.wiring import BUNDLED_CASCADES, load_cascade
from stages.cascade.detect import detect_one
from stages.cascade.metrics import DetectionMetrics, iou_matrix, match_frame, summarise

KINDS = ("rear", "side")
MODES = ("passive", "active")
REPORT = BUNDLED_CASCADES / "training.json"
needs_data = pytest.mark.skipif(not data.available(), reason="dev-only vehicle crops absent")
pytestmark = pytest.mark.skipif(not REPORT.is_file(), reason="no shipped cascades")


def held_out(kind: str) -> list[data.CropSet]:
    if kind == "rear":
        return [
            data.gti_positives(data.GTI_TEST_FOLDERS),
            data.cbcl_positives(False),
            data.gti_negatives(False),
        ]
    return [data.uiuc(True, False), data.uiuc(False, False)]


@pytest.fixture(scope="module")
def real() -> dict[tuple[str, str], DetectionMetrics]:
    out = {}
    for kind in KINDS:
        sets = held_out(kind)
        for mode in MODES:
            clf, window = load_cascade(BUNDLED_CASCADES / f"{kind}_{mode}.xml")
            out[kind, mode] = evaluate(clf, window, sets)
    return out


@pytest.fixture(scope="module")
def synthetic() -> dict[str, DetectionMetrics]:
    """The rear cascade on synthetic front-camera drives (seed 0), vehicles of at least 20x20 px."""
    frames = list(synth_frames(("approach", "cut_in", "receding", "curved"), (0,), every=10))
    out = {}
    for mode in MODES:
        clf, window = load_cascade(BUNDLED_CASCADES / f"rear_{mode}.xml")
        counts = []
        for gray, truth, ignore in frames:
            boxes = [tuple(b) for b in detect_one(clf, gray, window, 1.1, 3)[0]]
            c = match_frame(boxes, truth)
            matched = {d for d, _ in c.matched}
            # A detection on a vehicle too small or hidden to count is neither true nor false.
            false = [
                b
                for d, b in enumerate(boxes)
                if d not in matched and not (ignore and iou_matrix([b], ignore).max() >= 0.5)
            ]
            counts.append(type(c)(c.true, len(false), c.missed, c.matched))
        out[mode] = summarise(counts)
    return out


def test_shipped_cascades_load_in_cv2() -> None:
    for kind in KINDS:
        for mode in MODES:
            clf = cv2.CascadeClassifier(str(BUNDLED_CASCADES / f"{kind}_{mode}.xml"))
            assert not clf.empty()


@needs_data
def test_held_out_numbers_are_the_recorded_ones(real) -> None:  # type: ignore[no-untyped-def]
    """The numbers in replay/cascades/training.json (and the README) are what the cascades give."""
    report = json.loads(REPORT.read_text())["cascades"]
    for (kind, mode), m in real.items():
        rec = report[kind][mode]["held_out"]
        print(
            f"{kind} {mode}: TDR {m.TDR:.3f} FPR {m.FPR:.3f} AFF {m.AFF:.3f} ATF {m.ATF:.3f} AFV {m.AFV:.3f}"
        )
        for key in ("TDR", "FPR", "AFF"):
            assert getattr(m, key) == pytest.approx(rec[key]), (kind, mode, key)


@needs_data
@pytest.mark.parametrize("kind", KINDS)
def test_cascades_find_held_out_vehicles(real, kind: str) -> None:  # type: ignore[no-untyped-def]
    """Each cascade finds most held-out vehicles of its view (floor: half; the thesis reports 98.6 %)."""
    for mode in MODES:
        assert real[kind, mode].TDR >= 0.5, (kind, mode, real[kind, mode].TDR)


def _frames_metrics(clf, window, frames) -> DetectionMetrics:  # type: ignore[no-untyped-def]
    counts = []
    for gray, truth, ignore in frames:
        boxes = [tuple(b) for b in detect_one(clf, gray, window, 1.1, 3)[0]]
        c = match_frame(boxes, truth)
        matched = {d for d, _ in c.matched}
        false = [
            b
            for d, b in enumerate(boxes)
            if d not in matched and not (ignore and iou_matrix([b], ignore).max() >= 0.5)
        ]
        counts.append(type(c)(c.true, len(false), c.missed, c.matched))
    return summarise(counts)


def udacity_frames() -> list:
    """The real Udacity clip's frames labelled by hand (tests/data/udacity_vehdet_vehicles.json)."""
    from pathlib import Path

    from replay.readers import open_recording

    root = Path(__file__).resolve().parents[1]
    lab = json.loads((root / "tests/data/udacity_vehdet_vehicles.json").read_text())
    frames = {f.index: f for f in open_recording(root / lab["recording"]).frames()}
    return [
        (
            cv2.cvtColor(frames[int(k)].image, cv2.COLOR_BGR2GRAY),
            [tuple(b) for b in boxes],
            [tuple(b) for b in lab["ignore"]],
        )
        for k, boxes in lab["frames"].items()
    ]


def test_rear_cascades_on_synthetic_drives_and_real_labelled_frames(synthetic) -> None:  # type: ignore[no-untyped-def]
    """The rear cascades on whole frames: seed-0 synthetic drives and the hand-labelled Udacity
    frames (min-neighbours 3). The thesis' claim holds there too: the active cascade makes fewer
    false detections per frame (AFF) at a detection rate no more than 2 points lower."""
    ud = udacity_frames()
    real = {}
    for mode in MODES:
        clf, window = load_cascade(BUNDLED_CASCADES / f"rear_{mode}.xml")
        real[mode] = u = _frames_metrics(clf, window, ud)
        s = synthetic[mode]
        print(
            f"rear {mode}: synthetic TDR {s.TDR:.3f} FPR {s.FPR:.3f} AFF {s.AFF:.2f}; "
            f"Udacity TDR {u.TDR:.3f} FPR {u.FPR:.3f} AFF {u.AFF:.2f}"
        )
        assert s.actual > 20 and u.actual == 8
    for frames in (synthetic, real):
        assert frames["active"].AFF < frames["passive"].AFF
        assert frames["active"].TDR >= frames["passive"].TDR - 0.02


def test_fewer_false_detections_on_held_out_real_clips() -> None:
    """Whole real frames held out from training (dev-only clips c02 and nc03, every 4th frame): the
    detections the teacher does not back, per frame, are the recorded ones, and the active cascades
    make at most half as many as the passive ones."""
    from replay.stacks.cascade.mining import mine_frames
    from replay.stacks.cascade.road_frames import dev_clips_root, road_frames
    from replay.stacks.cascade.teacher import teacher_detector
    from scripts.train_cascades import CLIP_EVERY, HELD_OUT_CLIPS, TEACHER

    root = dev_clips_root()
    if not all((root / c).is_file() for c in (*HELD_OUT_CLIPS, TEACHER)):
        pytest.skip("dev-only clips or teacher absent")
    held = road_frames([root / c for c in HELD_OUT_CLIPS], teacher_detector(root / TEACHER), every=CLIP_EVERY)
    report = json.loads(REPORT.read_text())["cascades"]
    for kind in KINDS:
        per_frame = {}
        for mode in MODES:
            clf, window = load_cascade(BUNDLED_CASCADES / f"{kind}_{mode}.xml")
            unbacked = mine_frames(
                clf, window, ((r.gray, [], r.masked) for r in held), max_fp_per_frame=10**6
            )
            per_frame[mode] = len(unbacked.false_positives) / len(held)
            assert per_frame[mode] == pytest.approx(
                report[kind][mode]["held_out_clips"]["unbacked_per_frame"]
            )
        print(
            f"{kind}: {per_frame['passive']:.2f} -> {per_frame['active']:.2f} unbacked detections per frame"
        )
        assert per_frame["active"] <= 0.5 * per_frame["passive"]


@needs_data
@pytest.mark.parametrize("kind", KINDS)
def test_active_cuts_false_positives_at_the_same_detection_rate(real, kind: str) -> None:  # type: ignore[no-untyped-def]
    """Thesis Table 5-2: FPR 0.24 -> 0.11 at TDR 98.6 -> 98.8 %. Here: the active FPR at most 3/4 of
    the passive one ("clearly below"), and the active TDR no more than 2 points below the passive."""
    p, a = real[kind, "passive"], real[kind, "active"]
    assert a.FPR <= 0.75 * p.FPR, (p.FPR, a.FPR)
    assert a.TDR >= p.TDR - 0.02, (p.TDR, a.TDR)
    assert a.AFF < p.AFF
