"""Stream one recording's frames through one or more variants into a Rerun recording."""

from __future__ import annotations

import hashlib
import json
import signal
import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import rerun as rr

from replay.blueprint import build_blueprint
from replay.frames import Recording
from replay.manifest import INFO_ENTITY, PROPERTY, RunManifest, make_manifest, manifest_markdown
from replay.markers import RunScore, score_run
from replay.markers_log import log_markers, marker_views
from replay.pipeline import Pipeline
from replay.rerun_log import (
    GroundTruthLogger,
    ImageStreams,
    ResultLogger,
    log_ground_truth_styles,
    set_frame_time,
)
from replay.signals import TRUTH_PROPERTY
from replay.variants import Variant

APPLICATION_ID = "adas_replay"
SUMMARY_ENTITY = "/markers/summary"
# Fewer, larger chunks: every chunk costs the .rrd writer a footer entry kept in memory until the
# end, and the default 200 ms tick cut a 2000-frame run of two variants into enough of them to
# grow RSS by ~600 MB (2 s: +80 MB). A kill -9 loses up to the last 2 s (Ctrl-C, SIGTERM: nothing).
BATCHER = rr.ChunkBatcherConfig(flush_tick=2.0, flush_num_bytes=8 * 2**20)
LiveMode = Literal["spawn", "serve-web", "connect"]


@dataclass(frozen=True)
class LiveSink:
    mode: LiveMode
    url: str | None = None  # for "connect"
    port: int = 9876


@dataclass(frozen=True)
class RunSummary:
    recording: str
    output: Path
    frames: int
    seconds: float
    interrupted: bool
    live_url: str | None = None
    score: RunScore | None = None  # the markers: alarms and detections against the truth, disagreements

    @property
    def fps(self) -> float:
        return self.frames / self.seconds if self.seconds > 0 else 0.0


class StopRequest:
    """Ctrl-C / SIGTERM set a flag the frame loop checks between frames.

    Raising from the handler instead would land inside whatever runs at that moment, often a
    Rerun log call, which catches exceptions and warns: the run would go on. A second signal
    while stopping falls back to the default behaviour.
    """

    def __init__(self) -> None:
        self.requested = False

    def _handler(self, signum: int, frame: object) -> None:
        if self.requested:
            raise KeyboardInterrupt
        self.requested = True

    @contextmanager
    def installed(self) -> Iterator[StopRequest]:
        previous = {}
        try:
            for sig in (signal.SIGINT, signal.SIGTERM):
                previous[sig] = signal.signal(sig, self._handler)
        except ValueError:  # not the main thread: leave signals alone
            pass
        try:
            yield self
        finally:
            for sig, handler in previous.items():
                signal.signal(sig, handler)


def recording_id(recording: Recording, variants: list[Variant]) -> str:
    """Stable id: the same drive and variants give the same Rerun recording id (determinism)."""
    key = "|".join([str(recording.path.resolve()), *[v.name for v in variants]])
    return hashlib.sha256(key.encode()).hexdigest()[:32]


def _open_stream(
    recording: Recording, variants: list[Variant], output: Path, live: LiveSink | None, blueprint: object
) -> tuple[rr.RecordingStream, str | None]:
    rec = rr.RecordingStream(
        APPLICATION_ID,
        recording_id=recording_id(recording, variants),
        batcher_config=BATCHER if live is None else None,  # a live viewer wants the 200 ms default
    )
    output.parent.mkdir(parents=True, exist_ok=True)
    sinks: list[object] = [rr.FileSink(str(output))]
    url = None
    if live is not None:
        if live.mode == "connect":
            url = live.url
            sinks.append(rr.GrpcSink(url))
        elif live.mode == "serve-web":
            sinks.append(rr.GrpcServerSink(bind_ip="127.0.0.1", port=live.port))
            url = f"rerun+http://127.0.0.1:{live.port}/proxy"
        else:  # spawn: start a native viewer, then stream to it
            rr.spawn(port=live.port, connect=False, recording=rec)
            url = f"rerun+http://127.0.0.1:{live.port}/proxy"
            sinks.append(rr.GrpcSink(url))
    rec.set_sinks(*sinks, default_blueprint=blueprint)  # type: ignore[arg-type]
    if live is not None and live.mode == "serve-web":
        rr.serve_web_viewer(connect_to=url, open_browser=False)
    return rec, url


def _serve_until_interrupted(url: str | None) -> None:
    """The gRPC server lives as long as the recording stream: keep it up until Ctrl-C."""
    print(f"serving {url} (web viewer on http://localhost:9090); Ctrl-C to stop", file=sys.stderr)
    with StopRequest().installed() as stop:
        while not stop.requested:
            time.sleep(0.2)


def run_recording(
    recording: Recording,
    variants: list[Variant],
    output: Path,
    *,
    start: int = 0,
    stop: int | None = None,
    live: LiveSink | None = None,
    progress: Callable[[int], None] | None = None,
    command: list[str] | None = None,
    note: str = "",
    report_frames: tuple[int, int] | None = None,
    camera_toml: str | None = None,
    video: bool = False,
) -> RunSummary:
    """Replay ``recording`` through every variant, logging frames, ground truth and stage results,
    the run's manifest (``replay.manifest``) and, at the end, its markers (``replay.markers``).

    Ctrl-C or SIGTERM stops early and still finishes a readable .rrd of the frames processed.
    ``video`` logs the camera and the stabilised frames as H.264 ``VideoStream`` instead of JPEG
    (a recording's own H.264/H.265 packets are passed through either way).
    """
    # Builds and checks every stage before any output.
    pipelines = [Pipeline(v, recording.camera) for v in variants]
    with_truth = recording.has_ground_truth
    members = {p.variant.name: (p.stack, p.stage_names) for p in pipelines}
    blueprint = build_blueprint(
        members,
        with_ground_truth=with_truth,
        extra_series=marker_views(
            [p.variant.name for p in pipelines if p.stack.scoring.warning is not None],
            [p.variant.name for p in pipelines if p.stack.scoring.detections is not None and with_truth],
        ),
        summary=SUMMARY_ENTITY,
    )
    rec, url = _open_stream(recording, variants, output, live, blueprint)
    manifest = make_manifest(
        recording.path,
        recording.name,
        [(p.variant, p.stage_names) for p in pipelines],
        start=start,
        stop=stop,
        has_ground_truth=with_truth,
        command=command,
        camera_toml=camera_toml,
        note=note,
        report_frames=report_frames,
    )
    if recording.camera is not None:
        manifest.extra.update(width=recording.camera.width, height=recording.camera.height)
    _log_manifest(rec, manifest)
    if with_truth:
        log_ground_truth_styles(rec)
    for pipeline in pipelines:
        pipeline.stack.log_static(rec, pipeline.variant.name, pipeline.stage_names)
    truth_logger = GroundTruthLogger()
    images = ImageStreams(rec, video=video, fps=recording.fps or 30.0)
    result_logger = ResultLogger(rec, images)
    count = 0
    interrupted = False
    began = time.perf_counter()
    try:
        with StopRequest().installed() as stop_request:
            for frame in recording.frames(start, stop):
                if stop_request.requested:
                    interrupted = True
                    break
                set_frame_time(rec, frame)
                images.log("/camera", frame.image, frame.jpeg, frame.video)
                if count == 0 and "width" not in manifest.extra:
                    manifest.extra.update(width=frame.image.shape[1], height=frame.image.shape[0])
                    _log_manifest(rec, manifest)
                if frame.ground_truth is not None:
                    if count == 0:
                        truth = {"collision_frame": frame.ground_truth.collision_frame}
                        rec.send_property(TRUTH_PROPERTY, rr.AnyValues(json=json.dumps(truth)))
                    truth_logger.log(rec, frame.ground_truth)
                for pipeline in pipelines:
                    results = pipeline.process(frame)
                    for stage, result in results.items():
                        result_logger.log(f"/{pipeline.variant.name}/{stage}", result)
                count += 1
                if progress is not None:
                    progress(count)
    except KeyboardInterrupt:
        interrupted = True
    finally:
        seconds = time.perf_counter() - began
        images.close()
        rec.flush()
        score = None
        if count:
            try:
                score = _log_run_markers(rec, output)
            except Exception as exc:  # scoring must never cost the run: the .rrd is still finished
                print(f"replay: warning: {output}: markers not computed ({exc})", file=sys.stderr)
        if live is not None and live.mode == "serve-web" and not interrupted:
            _serve_until_interrupted(url)
        # Writes the footer: the .rrd is complete and readable, however the loop ended.
        rec.disconnect()
    return RunSummary(recording.name, output, count, seconds, interrupted, url, score)


def _log_manifest(rec: rr.RecordingStream, manifest: RunManifest) -> None:
    rec.send_property(PROPERTY, rr.AnyValues(manifest=manifest.to_json()))
    rec.log(
        INFO_ENTITY,
        rr.TextDocument(manifest_markdown(manifest), media_type=rr.MediaType.MARKDOWN),
        static=True,
    )


def _log_run_markers(rec: rr.RecordingStream, output: Path) -> RunScore:
    """Score what has been written so far (read back from the file) and log its markers."""
    from replay.signals import read_run

    run = read_run(output)
    score = score_run(run)
    log_markers(rec, score, run.time_ns)
    rec.flush()
    return score
