"""Bad input: one line on stderr naming the file and the problem, exit code 2, no traceback."""

from __future__ import annotations

from pathlib import Path

import pytest
from foxglove_schemas_protobuf.Log_pb2 import Log
from mcap_protobuf.writer import Writer as ProtobufWriter

from tests.conftest import run_cli


def _assert_one_line_error(result, path: Path, words: str) -> None:  # type: ignore[no-untyped-def]
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert result.returncode == 2, result.stderr
    assert "Traceback" not in result.stderr
    assert len(lines) == 1, result.stderr
    assert str(path) in lines[0] and words in lines[0], lines[0]


def test_missing_file(tmp_path: Path) -> None:
    missing = tmp_path / "nope.mcap"
    _assert_one_line_error(run_cli("run", str(missing), "-o", str(tmp_path / "x.rrd")), missing, "not found")


def test_not_an_mcap(tmp_path: Path) -> None:
    fake = tmp_path / "fake.mcap"
    fake.write_text("this is not an mcap file")
    _assert_one_line_error(run_cli("run", str(fake), "-o", str(tmp_path / "x.rrd")), fake, "not an MCAP")


def test_truncated_mcap(tmp_path: Path, small_video: Path) -> None:
    good = tmp_path / "good.mcap"
    assert run_cli("import", str(small_video), "-o", str(good)).returncode == 0
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(good.read_bytes()[: good.stat().st_size // 2])
    result = run_cli("run", str(cut), "-o", str(tmp_path / "x.rrd"))
    _assert_one_line_error(result, cut, "MCAP")


def test_mcap_without_image_channel(tmp_path: Path) -> None:
    path = tmp_path / "logs.mcap"
    with ProtobufWriter(str(path)) as writer:
        writer.write_message("/rosout", Log(message="hello"), log_time=1, publish_time=1)
    _assert_one_line_error(run_cli("run", str(path), "-o", str(tmp_path / "x.rrd")), path, "no image channel")


@pytest.mark.parametrize("suffix", [".mp4", ".avi"])
def test_unreadable_video(tmp_path: Path, suffix: str) -> None:
    path = tmp_path / f"broken{suffix}"
    path.write_bytes(b"\x00\x01garbage" * 100)
    _assert_one_line_error(run_cli("run", str(path), "-o", str(tmp_path / "x.rrd")), path, "unreadable video")
    _assert_one_line_error(
        run_cli("import", str(path), "-o", str(tmp_path / "x.mcap")), path, "unreadable video"
    )


def test_bad_variant_parameter(tmp_path: Path, small_video: Path) -> None:
    variant = tmp_path / "v.toml"
    variant.write_text('name = "v"\n[global_motion]\nsigma = 2.0\n')
    result = run_cli("run", str(small_video), "--variant", str(variant), "-o", str(tmp_path / "x.rrd"))
    _assert_one_line_error(result, variant, "unknown key 'sigma' (did you mean 'sigma_h'?)")
    variant.write_text('name = "v"\n[global_motion]\nr = 5\n')
    result = run_cli("run", str(small_video), "--variant", str(variant), "-o", str(tmp_path / "x.rrd"))
    _assert_one_line_error(result, variant, "perfect square")
    result = run_cli("run", str(small_video), "--variant", "no_such_variant", "-o", str(tmp_path / "x.rrd"))
    _assert_one_line_error(result, Path("no_such_variant"), "bundled variant")
    assert not (tmp_path / "x.rrd").exists()  # bad configuration fails before any output


def test_spawn_without_a_display_says_so(
    tmp_path: Path, small_video: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    result = run_cli("run", str(small_video), "--spawn", "-o", str(tmp_path / "x.rrd"))
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert result.returncode == 2 and len(lines) == 1 and "--spawn needs a display" in lines[0]
