"""OpenCV cascade XML (the ``opencv_traincascade`` format, HAAR features, BOOST stages of stumps).

Written so that ``cv2.CascadeClassifier`` loads and runs the cascades trained by
``stages.cascade.train`` (Narayanan 2013, section 3.2 trains with OpenCV's tool; OpenCV 4's pip wheels
no longer ship it). Each stump is written as ``internalNodes = 0 -1 featureIdx threshold`` with
``leafValues = left right``: left when the feature value is below the threshold. Only the features the
stages use are written, renumbered.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from stages.cascade.haar import Cascade, HaarFeatures, Stage


def _f(x: float) -> str:
    return repr(float(np.float32(x)))


def cascade_to_xml(cascade: Cascade) -> str:
    """The cascade as OpenCV XML text."""
    used = sorted({int(i) for st in cascade.stages for i in st.feature})
    remap = {old: new for new, old in enumerate(used)}
    W, H = cascade.window
    out: list[str] = [
        '<?xml version="1.0"?>',
        "<opencv_storage>",
        "<cascade>",
        "  <stageType>BOOST</stageType>",
        "  <featureType>HAAR</featureType>",
        f"  <height>{H}</height>",
        f"  <width>{W}</width>",
        "  <stageParams>",
        "    <boostType>GAB</boostType>",
        f"    <minHitRate>{cascade.min_hit_rate!r}</minHitRate>",
        f"    <maxFalseAlarm>{cascade.max_false_alarm!r}</maxFalseAlarm>",
        "    <weightTrimRate>1.</weightTrimRate>",
        "    <maxDepth>1</maxDepth>",
        f"    <maxWeakCount>{max((len(s.feature) for s in cascade.stages), default=0)}</maxWeakCount>",
        "  </stageParams>",
        "  <featureParams>",
        "    <maxCatCount>0</maxCatCount>",
        "    <featSize>1</featSize>",
        "    <mode>ALL</mode>",
        "  </featureParams>",
        f"  <stageNum>{len(cascade.stages)}</stageNum>",
        "  <stages>",
    ]
    for k, st in enumerate(cascade.stages):
        out += [
            f"    <!-- stage {k} -->",
            "    <_>",
            f"      <maxWeakCount>{len(st.feature)}</maxWeakCount>",
            f"      <stageThreshold>{_f(st.stage_threshold)}</stageThreshold>",
            "      <weakClassifiers>",
        ]
        for fi, thr, lv, rv in zip(st.feature, st.threshold, st.left, st.right, strict=True):
            out += [
                "        <_>",
                f"          <internalNodes>0 -1 {remap[int(fi)]} {_f(thr)}</internalNodes>",
                f"          <leafValues>{_f(lv)} {_f(rv)}</leafValues>",
                "        </_>",
            ]
        out += ["      </weakClassifiers>", "    </_>"]
    out += ["  </stages>", "  <features>"]
    for old in used:
        out.append("    <_>")
        out.append("      <rects>")
        for (x, y, w, h), wt in zip(cascade.features.rects[old], cascade.features.weights[old], strict=True):
            if wt != 0:
                out.append(f"        <_>{x} {y} {w} {h} {_f(wt)}</_>")
        out.append("      </rects>")
        out.append("      <tilted>0</tilted>")
        out.append("    </_>")
    out += ["  </features>", "</cascade>", "</opencv_storage>", ""]
    return "\n".join(out)


def write_cascade(cascade: Cascade, path: str | Path) -> None:
    """Write the cascade as OpenCV XML."""
    Path(path).write_text(cascade_to_xml(cascade))


def read_cascade(path: str | Path) -> Cascade:
    """Read a cascade written by ``write_cascade`` (or any HAAR/BOOST stump cascade in the new format).

    Raises ValueError when the file is not such a cascade.
    """
    try:
        root = ET.parse(str(path)).getroot()
    except ET.ParseError as exc:
        raise ValueError(f"not XML ({exc})") from exc
    c = root.find("cascade")
    if c is None or (c.findtext("featureType") or "").strip() != "HAAR":
        raise ValueError("not an OpenCV HAAR cascade")
    W, H = int(c.findtext("width")), int(c.findtext("height"))
    rects, weights = [], []
    for f in c.find("features"):
        rr = [[float(v) for v in r.text.split()] for r in f.find("rects")]
        rr += [[0, 0, 0, 0, 0.0]] * (3 - len(rr))
        rects.append([r[:4] for r in rr])
        weights.append([r[4] for r in rr])
    feats = HaarFeatures(
        (W, H),
        np.asarray(rects, np.int32),
        np.asarray(weights, np.float32),
        np.asarray(["?"] * len(rects)),
    )
    stages = []
    for s in c.find("stages"):
        fi, thr, lv, rv = [], [], [], []
        for wc in s.find("weakClassifiers"):
            node = wc.findtext("internalNodes").split()
            leaves = wc.findtext("leafValues").split()
            if len(node) != 4 or len(leaves) != 2:
                raise ValueError("only stumps (maxDepth 1) are supported")
            fi.append(int(node[2]))
            thr.append(float(node[3]))
            lv.append(float(leaves[0]))
            rv.append(float(leaves[1]))
        stages.append(
            Stage(
                np.asarray(fi, np.int64),
                np.asarray(thr, np.float32),
                np.asarray(lv, np.float32),
                np.asarray(rv, np.float32),
                float(s.findtext("stageThreshold")),
            )
        )
    sp = c.find("stageParams")
    hit = float(sp.findtext("minHitRate")) if sp is not None and sp.findtext("minHitRate") else 0.995
    fa = float(sp.findtext("maxFalseAlarm")) if sp is not None and sp.findtext("maxFalseAlarm") else 0.5
    return Cascade((W, H), feats, stages, hit, fa)
