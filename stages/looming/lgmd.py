"""Looming detection with an LGMD (lobula giant movement detector) network.

The stage is the looming detector of "Improved Drosophila Visual Neural Network Application in
Vehicle Target Tracking and Collision Warning" (its formula 10 and Fig. 3). Structure and
parameter defaults follow the single-pathway LGMD1 of Yue & Rind, "Collision detection in complex
dynamic scenes using an LGMD-based visual neural network with feature enhancement", IEEE TNN 17
(2006), as coded by Q. Fu (``LGMDSingle.cs`` in fuqinbing/LGMD-Plus-and-GAs-Open-Source), called
"the reference" below; the FFI filter comes from Fu's later model in the same repository
(``LGMDs.cs``, after Fu et al., Neural Networks 2018).

Per frame ``t``, on the (optionally downsampled) grey image ``L`` in grey levels 0..255:

* photoreceptor layer, paper formula 10, P_ij(t) = 1/2 (L_ij(t) + f(L_ij)), read (as the paper's
  text and the reference do) as the luminance change plus its time-delayed value::

      P(t) = (1 - w_f) |L(t) - L(t-1)| + w_f P(t-1),   w_f = 1/2

  Outside the optional foreground mask P = 0 (the paper's "improved" variant: stabilised frames
  plus a foreground mask).
* excitation layer E(t) = P(t).
* inhibition layer, delayed and lateral: I(t) = P(t-1) * w_I (3x3 kernel, centre 0, sides 1/4,
  corners 1/8; borders replicated as in the reference).
* summation layer S(t) = E(t) - W_i I(t), kept where S >= T_s, else 0.
* membrane potential Y_lob(t) = 1 / (1 + exp(-sum(S) / (N_cell C_sig))), N_cell = cells per layer.
* feed-forward inhibition FFI(t) = a mean|P(t)| + (1 - a) FFI(t-1), a = dt / (dt + tau_ffi), the
  delayed (low-passed) whole-field mean; FFI >= T_ffi forces sum(S) = 0, i.e. Y_lob = 1/2, so
  whole-field motion (ego-motion, camera shake) cannot spike.
* spike when Y_lob >= T_sp; warning while at least N_ts spikes have come in a row (the
  reference's rule; we have no other rule from the paper).

Where ours differs from the reference, and why:

* P is rectified, |L(t) - L(t-1)|, where the reference keeps its sign: the stage is asked for a
  polarity-free luminance change, and a dark approaching object and a bright one (headlights)
  should both count.
* P keeps half of its delayed value (w_f = 1/2, the paper's formula 10); the reference has no
  such persistence (w_f = 0). ``w_f`` is a parameter so the reference can be run.
* The reference zeroes S wherever E * I <= 0. With a signed P that is a same-polarity gate; with a
  rectified P it would zero every cell that has no delayed inhibition, which are exactly the
  cells a fast edge (the looming cue) has just reached. We drop it and use Yue & Rind's
  S = E - I W_i.
* FFI: the reference (``LGMDSingle.cs``) uses mean|P(t-1)|, a one-frame delay. That delay is
  symmetric in time, so a receding object (the approach played backwards) spikes as long as an
  approaching one and warns. Fu's ``LGMDs.cs`` low-passes the FFI instead (tau 90 ms): it lags a
  growing stimulus but outlasts a sudden large one, the onset of a recession or a jolt, and it
  acts within the frame of a jolt rather than one frame late.
* With a mask, P is zeroed outside it before anything else, so the FFI sees only the foreground
  too; otherwise the parallax of a stabilised but still moving road would keep the FFI on.
* The warning is per frame (on while the run of spikes lasts) where the reference latches its
  collision flag until the model is restored; a replay viewer wants to see when it goes off.
* Optional downsampling (the reference runs at full resolution): the layers are per-cell means,
  so T_ffi and T_sp keep their meaning, at lower cost.

All thresholds are per frame (grey-level differences between consecutive frames), as in the
reference, which was set for video at about 30 fps: at other frame rates the same motion gives
other per-frame differences, so set ``time_interval`` and expect to revisit T_s, T_ffi and N_ts.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

# Yue & Rind (2006) / Fu's LGMDSingle.cs local inhibition kernel w_I: nearest neighbours 1/4,
# diagonal neighbours 1/8, no self-inhibition.
_REFERENCE_W_I: tuple[tuple[float, ...], ...] = (
    (0.125, 0.25, 0.125),
    (0.25, 0.0, 0.25),
    (0.125, 0.25, 0.125),
)


@dataclass(frozen=True)
class LGMDParams:
    """LGMD parameters, named as in Yue & Rind (2006) and Fu's reference code (defaults from it)."""

    W_i: float = 0.6  # local inhibition bias W_i in S = E - I W_i (reference "Wi")
    T_s: float = 30.0  # S-layer threshold, grey levels (reference "Ts")
    T_ffi: float = 10.0  # FFI threshold on mean |P|, grey levels (reference "Tffi")
    T_sp: float = 0.78  # spike threshold on Y_lob (reference "Tsp")
    N_ts: int = 5  # consecutive spikes that make a warning (reference "Nts")
    C_sig: float = 1.0  # sigmoid coefficient: Y = 1/(1+exp(-K/(N_cell C_sig))) (reference "Csig")
    w_I: tuple[tuple[float, ...], ...] = _REFERENCE_W_I  # 3x3 lateral inhibition kernel w_I
    w_f: float = 0.5  # weight of the delayed term f in the paper's formula 10 (paper 1/2, reference 0)
    tau_ffi: float = 90.0  # FFI low-pass time constant, ms (Fu's LGMDs.cs "tau_lp[2]")
    time_interval: float = 1000.0 / 30.0  # frame interval, ms (reference "time_interval" = 1000/fps)
    downsample: int = 1  # integer factor the frame is shrunk by before the P layer

    def __post_init__(self) -> None:
        kernel = np.asarray(self.w_I, dtype=np.float64)
        if kernel.ndim != 2 or kernel.shape[0] != kernel.shape[1] or kernel.shape[0] % 2 != 1:
            raise ValueError(f"w_I must be a square kernel of odd size, got shape {kernel.shape}")
        if self.downsample < 1:
            raise ValueError(f"downsample must be >= 1, got {self.downsample}")
        if not 0.0 <= self.w_f < 1.0:
            raise ValueError(f"w_f must be in [0, 1), got {self.w_f}")
        if self.N_ts < 1:
            raise ValueError(f"N_ts must be >= 1, got {self.N_ts}")
        if self.tau_ffi < 0 or self.time_interval <= 0:
            raise ValueError(
                f"need tau_ffi >= 0 and time_interval > 0, got {self.tau_ffi}, {self.time_interval}"
            )
        if self.C_sig <= 0:
            raise ValueError(f"C_sig must be positive, got {self.C_sig}")


@dataclass(frozen=True)
class LGMDResult:
    """Layers and outputs of one LGMD step (layers at the downsampled resolution)."""

    photoreceptor: np.ndarray  # P(t), float32 (paper formula 10)
    excitation: np.ndarray  # E(t) = P(t), float32
    inhibition: np.ndarray  # I(t) = P(t-1) * w_I, float32
    summation: np.ndarray  # S(t) after the T_s threshold, float32 (zero while FFI-suppressed)
    membrane_potential: float  # Y_lob in [0.5, 1): sigmoid of sum(S) / (N_cell C_sig)
    ffi: float  # FFI(t): low-passed mean |P(t)| over the field, grey levels
    ffi_suppressed: bool  # FFI >= T_ffi, sum(S) forced to 0
    spike: bool  # Y_lob >= T_sp
    warning: bool  # at least N_ts spikes in a row
    threshold: float  # T_sp


class LGMD:
    """Stateful LGMD network; feed it consecutive frames of one camera through ``step``."""

    def __init__(self, params: LGMDParams = LGMDParams()) -> None:  # noqa: B008 - frozen, immutable
        self.params = params
        self._kernel = np.asarray(params.w_I, dtype=np.float32)
        self._prev_luminance: np.ndarray | None = None
        self._prev_p: np.ndarray | None = None
        # First-order low-pass coefficient of the FFI, as Fu's LowpassFilter: dt / (dt + tau).
        self._a_ffi = params.time_interval / (params.time_interval + params.tau_ffi)
        self._ffi = 0.0
        self._n_spikes = 0

    def reset(self) -> None:
        """Forget all delayed state, as at the start of a new sequence."""
        self._prev_luminance = None
        self._prev_p = None
        self._ffi = 0.0
        self._n_spikes = 0

    def _luminance(self, frame: np.ndarray) -> np.ndarray:
        """Photoreceptor input L: grey levels (0..255) as float32, downsampled by ``downsample``."""
        if frame.ndim == 3:
            frame = cv2.cvtColor(frame, cv2.COLOR_BGR2GRAY)
        elif frame.ndim != 2:
            raise ValueError(f"frame must be HxW or HxWx3, got shape {frame.shape}")
        k = self.params.downsample
        if k > 1:
            h, w = frame.shape
            # INTER_AREA averages each k x k block, so P stays a per-cell mean luminance change.
            frame = cv2.resize(frame, (max(1, w // k), max(1, h // k)), interpolation=cv2.INTER_AREA)
        return frame.astype(np.float32)

    def _mask(self, mask: np.ndarray, shape: tuple[int, ...]) -> np.ndarray:
        """Foreground mask as float32 0/1 at the layers' resolution."""
        m = np.asarray(mask).astype(np.uint8)
        if m.shape != shape:
            # A cell is foreground when most of its block is (area mean >= 1/2).
            m = cv2.resize(m * 255, (shape[1], shape[0]), interpolation=cv2.INTER_AREA) >= 128
        return m.astype(np.float32)

    def step(self, frame: np.ndarray, mask: np.ndarray | None = None) -> LGMDResult:
        """Advance one frame; frame is HxW uint8 grey or HxWx3 BGR, mask an optional bool mask of
        the frame at any size (HxW, or smaller with the same aspect)."""
        p = self.params
        lum = self._luminance(frame)
        if self._prev_luminance is None or self._prev_luminance.shape != lum.shape:
            # No previous frame: no luminance change yet, and a resolution change restarts the net.
            self.reset()
            self._prev_luminance = lum
            self._prev_p = np.zeros_like(lum)
        if mask is not None:
            # Any size of the frame's shape (a foreground found at a working width is smaller):
            # it is resized to the layers' grid anyway.
            mask_h, mask_w = np.asarray(mask).shape[:2]
            frame_h, frame_w = np.asarray(frame).shape[:2]
            if np.asarray(mask).ndim != 2 or abs(mask_w * frame_h - mask_h * frame_w) > max(frame_w, frame_h):
                raise ValueError(f"mask shape {np.asarray(mask).shape} does not match frame {frame.shape}")
        assert self._prev_p is not None

        # Formula 10: rectified luminance change, blended with the delayed P when w_f > 0.
        photo = cv2.absdiff(lum, self._prev_luminance)
        if p.w_f > 0.0:
            photo = cv2.addWeighted(photo, 1.0 - p.w_f, self._prev_p, p.w_f, 0.0)
        if mask is not None:
            photo *= self._mask(mask, lum.shape)

        # Delayed lateral inhibition from last frame's P; replicate borders as the reference does.
        inhibition = cv2.filter2D(self._prev_p, -1, self._kernel, borderType=cv2.BORDER_REPLICATE)
        # Low-passed mean |P|: it lags a growing stimulus (looming) but outlasts a sudden
        # large one (onset of recession, a jolt), which the one-frame delay does not.
        ffi = self._a_ffi * float(photo.mean(dtype=np.float64)) + (1.0 - self._a_ffi) * self._ffi
        suppressed = ffi >= p.T_ffi
        if suppressed:
            summation = np.zeros_like(photo)
        else:
            summation = photo - p.W_i * inhibition
            summation[summation < p.T_s] = 0.0
        n_cell = summation.size
        k_sum = float(summation.sum(dtype=np.float64))
        y_lob = float(1.0 / (1.0 + np.exp(-k_sum / (n_cell * p.C_sig))))

        spike = y_lob >= p.T_sp
        self._n_spikes = self._n_spikes + 1 if spike else 0
        warning = self._n_spikes >= p.N_ts

        # The layer doubles as next frame's delayed state: make it read-only so callers cannot
        # change the network's memory through the result.
        photo.flags.writeable = False
        self._prev_luminance = lum
        self._prev_p = photo
        self._ffi = ffi
        return LGMDResult(
            photoreceptor=photo,
            excitation=photo,
            inhibition=inhibition,
            summation=summation,
            membrane_potential=y_lob,
            ffi=ffi,
            ffi_suppressed=bool(suppressed),
            spike=bool(spike),
            warning=bool(warning),
            threshold=p.T_sp,
        )
