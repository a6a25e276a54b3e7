"""``replay compare A.rrd B.rrd -o AB.rrd``: two runs of one drive as one side-by-side recording.

Rerun cannot sync the timelines of two recordings (rerun issue #9766), so the two runs become one:
the drive's frames and truth from A, every variant of both under its own prefix, on the same
``frame`` and ``time`` timelines, with the blueprint and the markers a run has. Variant names that
clash (two commits' ``improved``) get a suffix, ``improved-a`` and ``improved-b``: a hyphen, not the
``@`` one might expect, because Rerun entity paths reserve ``@`` (it would need escaping in every
query and shows as ``improved\\@a``).
"""

from __future__ import annotations

import dataclasses
import warnings
from pathlib import Path

import rerun as rr

from replay.blueprint import build_blueprint
from replay.errors import InputError
from replay.manifest import RunManifest
from replay.markers import RunScore
from replay.signals import read_manifest
from replay.stacks import get_stack

SHARED = ("/camera", "/ground_truth", "/run", "/markers", "/__properties")


def _renames(
    a: RunManifest, b: RunManifest, suffixes: tuple[str, str]
) -> tuple[dict[str, str], dict[str, str]]:
    names_a = {v.name for v in a.variants}
    names_b = {v.name for v in b.variants}
    clash = names_a & names_b
    ra = {n: (f"{n}-{suffixes[0]}" if n in clash else n) for n in names_a}
    rb = {n: (f"{n}-{suffixes[1]}" if n in clash else n) for n in names_b}
    if len(set(ra.values()) | set(rb.values())) != len(ra) + len(rb):
        raise InputError(Path(suffixes[1]), "the renamed variants still clash; choose other --names")
    return ra, rb


def _renamed(chunk: rr.chunk.Chunk, renames: dict[str, str]) -> rr.chunk.Chunk:
    path = str(chunk.entity_path)
    for old, new in renames.items():
        if old != new and (path == f"/{old}" or path.startswith(f"/{old}/")):
            return chunk.with_entity_path(f"/{new}{path[len(old) + 1 :]}")
    return chunk


def _is_shared(chunk: rr.chunk.Chunk) -> bool:
    path = str(chunk.entity_path)
    return any(path == p or path.startswith(p + "/") for p in SHARED)


def compare_runs(
    a: Path, b: Path, output: Path, suffixes: tuple[str, str] = ("a", "b")
) -> tuple[RunManifest, RunScore]:
    from replay.markers_log import marker_views
    from replay.runner import APPLICATION_ID, SUMMARY_ENTITY, _log_manifest, _log_run_markers

    ma, mb = read_manifest(a), read_manifest(b)
    if ma.recording_name != mb.recording_name:
        raise InputError(
            b, f"is a run of {mb.recording_name!r}, {a} of {ma.recording_name!r}: not the same drive"
        )
    ra, rb = _renames(ma, mb, suffixes)
    variants = [dataclasses.replace(v, name=ra[v.name]) for v in ma.variants] + [
        dataclasses.replace(v, name=rb[v.name]) for v in mb.variants
    ]
    manifest = dataclasses.replace(
        ma,
        variants=variants,
        command=f"replay compare {a} {b} -o {output}",
        extra={**ma.extra, "compared": [_origin(a, ma), _origin(b, mb)]},
    )
    members = {v.name: (get_stack(v.stack), v.stages) for v in variants}
    blueprint = build_blueprint(
        members,
        with_ground_truth=ma.has_ground_truth,
        extra_series=marker_views(
            [v.name for v in variants if get_stack(v.stack).scoring.warning is not None],
            [
                v.name
                for v in variants
                if get_stack(v.stack).scoring.detections is not None and ma.has_ground_truth
            ],
        ),
        summary=SUMMARY_ENTITY,
    )
    key = f"compare|{a.resolve()}|{b.resolve()}"
    rec = rr.RecordingStream(APPLICATION_ID, recording_id=recording_id_for(key))
    output.parent.mkdir(parents=True, exist_ok=True)
    rec.save(str(output), default_blueprint=blueprint)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # runs cut short have no footer; stream() reads them whole
        rec.send_chunks(
            [
                _renamed(c, ra)
                for c in rr.chunk.RrdReader(str(a)).stream()
                if not _starts(c, "/markers", "/run")
            ]
        )
        rec.send_chunks([_renamed(c, rb) for c in rr.chunk.RrdReader(str(b)).stream() if not _is_shared(c)])
    for v in variants:  # the series' names carry the variant's name: log them again, renamed
        get_stack(v.stack).log_static(rec, v.name, v.stages)
    _log_manifest(rec, manifest)
    rec.flush()
    score = _log_run_markers(rec, output)
    rec.disconnect()
    return manifest, score


def _starts(chunk: rr.chunk.Chunk, *prefixes: str) -> bool:
    path = str(chunk.entity_path)
    return any(path == p or path.startswith(p + "/") for p in prefixes)


def _origin(path: Path, manifest: RunManifest) -> dict[str, object]:
    return {
        "file": str(path),
        "commit": manifest.commit,
        "dirty": manifest.dirty,
        "variants": [v.name for v in manifest.variants],
    }


def recording_id_for(key: str) -> str:
    import hashlib

    return hashlib.sha256(key.encode()).hexdigest()[:32]
