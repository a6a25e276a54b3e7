"""Weather recognition (seed 000, formulas 4-9) scored on rendered drives not used for fitting."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from replay.stacks.looming.wiring import STAGES
from replay.variants import build_params, load_variant
from scripts.fit_weather import FIT_SEEDS
from stages.looming.weather import LABELS, WeatherClassifier, fit_weather_weights, weather_features

HELD_OUT_SEEDS = (7, 8)
SCENARIOS = ("approach", "shaky", "overtaking", "rear_view")  # rear_view and overtaking never fitted


def bundled_classifier(variant: str = "improved") -> WeatherClassifier:
    values = dict(load_variant(variant).stages)["weather"]
    params = build_params(STAGES["weather"].params_type, values, load_variant(variant).source, "weather")
    return WeatherClassifier(params)


def test_accuracy_on_drives_not_used_for_fitting() -> None:
    from replay.synth import make_scenario, synthesize

    assert not set(HELD_OUT_SEEDS) & set(FIT_SEEDS)
    classifier = bundled_classifier()
    correct = total = 0
    confusion: dict[tuple[str, str], int] = {}
    for name in SCENARIOS:
        for weather in ("sunny", "overcast", "foggy"):
            for seed in HELD_OUT_SEEDS:
                scenario = make_scenario(name, seed=seed, n_frames=24, weather=weather)
                for frame in synthesize(scenario):
                    if frame.index % 6:
                        continue
                    result = classifier.classify(cv2.cvtColor(frame.image, cv2.COLOR_BGR2GRAY))
                    truth = frame.ground_truth.weather
                    confusion[(truth, result.label)] = confusion.get((truth, result.label), 0) + 1
                    correct += result.label == truth
                    total += 1
    accuracy = correct / total
    print(f"weather accuracy {accuracy:.3f} on {total} held-out frames; confusion {confusion}")
    assert accuracy >= 0.90, confusion


def test_features_follow_their_definitions() -> None:
    flat = np.full((40, 60), 128, np.uint8)
    f = weather_features(flat)
    assert f.B == pytest.approx(128 / 255)
    assert f.A == 0.0 and f.C == 0.0 and f.sigma == 0.0 and f.R == 1.0 and f.e == 0.0
    stripes = np.zeros((40, 60), np.uint8)
    stripes[:, ::2] = 255  # every horizontal neighbour pair differs by 255, vertical ones by 0
    f = weather_features(stripes)
    assert f.C == pytest.approx(40 * 59 / (40 * 59 + 39 * 60))  # share of pairs differing by 255
    assert f.e == pytest.approx(1 / 8)  # two equally likely grey levels: 1 bit of 8
    assert f.sigma == pytest.approx(0.5, abs=0.01)
    assert f.R == pytest.approx(1 / (1 + f.sigma**2))


def test_fit_recovers_separable_classes() -> None:
    rng = np.random.default_rng(0)
    centres = {"sunny": 0.0, "overcast": 3.0, "foggy": 6.0}
    labels = [LABELS[i % 3] for i in range(90)]
    features = np.array([rng.normal(centres[label], 0.3, 6) for label in labels])
    a, mean, std = fit_weather_weights(features, labels)
    scores = a[:, 0] + ((features - mean) / std) @ a[:, 1:].T
    predicted = [LABELS[i] for i in np.argmax(scores, axis=1)]
    assert predicted == labels


@pytest.mark.parametrize("size", [(1280, 720), (432, 240)], ids=["1280x720", "432x240"])
def test_accuracy_at_other_frame_sizes(size: tuple[int, int]) -> None:
    """The bundled weights at frame sizes they were not fitted at (640x360): the features are
    computed at the variant's working width (320 px), so a 1280x720 frame is judged as a 640x360
    one; held-out seeds as above."""
    from dataclasses import replace

    from replay.synth import make_scenario, synthesize

    width, height = size
    classifier = bundled_classifier()
    assert classifier.params.working_width == 320
    correct = total = 0
    for name in SCENARIOS:
        for weather in ("sunny", "overcast", "foggy"):
            base = make_scenario(name, seed=HELD_OUT_SEEDS[0], n_frames=13, weather=weather)
            camera = base.camera.with_size(width, height)
            for frame in synthesize(replace(base, camera=camera)):
                if frame.index % 6:
                    continue
                result = classifier.classify(cv2.cvtColor(frame.image, cv2.COLOR_BGR2GRAY))
                correct += result.label == frame.ground_truth.weather
                total += 1
    print(f"weather accuracy at {width}x{height}: {correct / total:.3f} on {total} frames")
    assert correct / total >= 0.90


def test_the_prevailing_weather_ignores_a_flicker() -> None:
    """What the weather adapts follows the label most frequent over the last second: a few frames
    read otherwise (c29 reads overcast on 10 of its 242 frames) change nothing; a lasting
    change takes over within the window."""
    from stages.looming.weather import PrevailingWeather

    prevailing = PrevailingWeather(window_s=1.0)
    labels = ["sunny"] * 30 + ["overcast"] * 6 + ["sunny"] * 30 + ["foggy"] * 60
    out = [prevailing.update(i / 30.0, label) for i, label in enumerate(labels)]
    assert set(out[:66]) == {"sunny"}
    switched = out.index("foggy")
    assert 66 < switched <= 66 + 16 and set(out[switched:]) == {"foggy"}
