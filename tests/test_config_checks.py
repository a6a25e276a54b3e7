"""Configs checked before the first frame: unknown keys with the closest name, wrong types, NaN,
negative numbers, missing keys, a stage whose input stage is missing; every bundled variant and
camera passes. Each error is the CLI's one line naming the file, with exit code 2 and no .rrd."""

from __future__ import annotations

from pathlib import Path

import pytest

from replay.camera_toml import camera_from_dict
from replay.errors import InputError
from replay.param_check import check_fields, closest
from replay.pipeline import Pipeline
from replay.variants import bundled_variants, load_variant
from stages.camera import CameraModel
from tests.conftest import run_cli


def _variant(tmp_path: Path, body: str, stack: str = "looming") -> Path:
    path = tmp_path / "v.toml"
    path.write_text(f'name = "v"\nstack = "{stack}"\n{body}')
    return path


def _error(path: Path) -> str:
    with pytest.raises(InputError) as caught:
        Pipeline(load_variant(path))
    text = str(caught.value)
    assert "\n" not in text and text.startswith(str(path))
    return text


@pytest.mark.parametrize(
    ("body", "message"),
    [
        ("[global_motion]\nsigma_H = 1.0\n", "unknown key 'sigma_H' (did you mean 'sigma_h'?)"),
        ("[lgmd]\nt_sp = 0.7\n", "unknown key 't_sp' (did you mean 'T_sp'?)"),
        ('[global_motion]\nsigma_h = "1.0"\n', "sigma_h = '1.0': expected a number"),
        ("[global_motion]\nr = 2.5\n", "r = 2.5: expected a whole number"),
        ("[global_motion]\nr = true\n", "r = True: expected a whole number"),
        ("[global_motion]\nsigma_h = nan\n", "sigma_h = nan: expected a number, got nan"),
        ("[global_motion]\nsigma_h = -1.0\n", "sigma_h = -1.0: must not be negative"),
        ("[global_motion]\nsigma_h = [1.0]\n", "sigma_h = [1.0]: expected a number"),
        ("[global_motion]\n[lgmd]\nT_sp = -0.5\n", "[lgmd] T_sp = -0.5: must not be negative"),
        ("[regions]\n", "[regions] needs [foreground] before it"),
    ],
)
def test_bad_stage_values_are_one_line_before_any_frame(tmp_path: Path, body: str, message: str) -> None:
    path = _variant(tmp_path, body)
    assert message in _error(path)


def test_the_cli_refuses_a_bad_variant_before_writing(tmp_path: Path) -> None:
    path = _variant(tmp_path, "[global_motion]\nsigma_h = nan\n")
    output = tmp_path / "x.rrd"
    result = run_cli("run", "--variant", str(path), "-o", str(output))
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert result.returncode == 2 and len(lines) == 1 and str(path) in lines[0]
    assert not output.exists()


def test_inf_switches_a_threshold_off(tmp_path: Path) -> None:
    # The paper's original keeps every motion vector: sigma_h = inf (replay/variants/original.toml).
    Pipeline(load_variant(_variant(tmp_path, "[global_motion]\nsigma_h = inf\n")))


@pytest.mark.parametrize("name", bundled_variants())
def test_every_bundled_variant_passes(name: str) -> None:
    Pipeline(load_variant(name))


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"fx": float("nan")}, "fx = nan: expected a number, got nan"),
        ({"fx": 0.0}, "focal lengths must be positive"),
        ({"fx": float("inf")}, "fx must be a finite number"),
        ({"fy": "500"}, "fy = '500': expected a number"),
        ({"width": 640.5}, "width = 640.5: expected a whole number"),
        ({"mounting_height_m": 0.0}, "mounting_height_m must be positive"),
        ({"facing": "up"}, "facing = 'up': expected one of 'front', 'rear'"),
        ({"distortion_model": "radial", "distortion": [0.1, "x"]}, "expected a number in the list"),
        ({"widht": 640}, "unknown key 'widht' (did you mean 'width'?)"),
    ],
)
def test_bad_camera_values(change: dict, message: str) -> None:  # type: ignore[type-arg]
    base = {"width": 640, "height": 360, "fx": 500.0, "fy": 500.0, "cx": 319.5, "cy": 179.5}
    with pytest.raises(InputError) as caught:
        camera_from_dict({**base, **change}, "cam.toml")
    assert message in str(caught.value) and "\n" not in str(caught.value)


def test_missing_camera_keys_and_signed_fields() -> None:
    with pytest.raises(InputError, match=r"missing key\(s\) cx, cy"):
        camera_from_dict({"width": 640, "height": 360, "fx": 500.0, "fy": 500.0}, "cam.toml")
    # Pitch is signed (up or down); a principal point may lie outside the image for a crop.
    camera = camera_from_dict(
        {"width": 640, "height": 360, "fx": 500.0, "fy": 500.0, "cx": -4.0, "cy": 179.5, "pitch_rad": -0.05},
        "cam.toml",
    )
    assert camera.pitch_rad == -0.05
    assert check_fields(CameraModel, {"width": 1}) is not None


def test_closest_name() -> None:
    assert closest("sigma_a", ["sigma_A", "sigma_h"]) == " (did you mean 'sigma_A'?)"
    assert closest("zzzz", ["sigma_A"]) == ""


def test_no_code_runs_from_input_files() -> None:
    """Input files are data: no eval / exec, no pickle (nor np.load with pickles, nor yaml.load
    with its object tags) anywhere in the package, the scripts or the benchmarks."""
    import re

    from tests.conftest import ROOT

    forbidden = re.compile(
        r"\beval\(|\bexec\(|\bimport pickle\b|\bpickle\.|allow_pickle\s*=\s*True|\byaml\.load\(|\bjoblib\b"
        r"|\bmarshal\.loads\("
    )
    hits = [
        f"{path.relative_to(ROOT)}:{number}: {line.strip()}"
        for folder in ("replay", "stages", "scripts", "bench")
        for path in sorted((ROOT / folder).rglob("*.py"))
        for number, line in enumerate(path.read_text().splitlines(), start=1)
        if forbidden.search(line)
    ]
    assert not hits, hits


def test_track_ids_past_uint16_still_draw(tmp_path: Path) -> None:
    """A 30-minute drive's track ids pass 65,535 (the soak reached 101,735): Rerun's class ids are
    uint16 and refused the whole component, with a warning on every frame, until they wrapped."""
    import warnings

    import rerun as rr

    from replay.rerun_log import track_class_ids, xyxy_boxes
    from tests.conftest import read_rrd

    ids = track_class_ids([3, 65_535, 65_536, 101_735])
    assert ids.tolist() == [3, 65_535, 0, 101_735 - 65_536]
    rec = rr.RecordingStream("class_ids_test")
    rec.save(str(tmp_path / "ids.rrd"))
    rec.set_time("frame", sequence=0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a RerunWarning here would be the old bug
        rec.log("/boxes", xyxy_boxes([[0, 0, 1, 1]] * 4, class_ids=ids))
    rec.disconnect()
    frame = read_rrd(tmp_path / "ids.rrd", "/boxes")
    assert list(frame["/boxes:Boxes2D:class_ids"].iloc[0]) == ids.tolist()
