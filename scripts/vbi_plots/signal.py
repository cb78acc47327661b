"""Signal processing as the analysis node does it: zero-phase Butterworth filters, the
amplitude spectrum of src/core/signal/spectrum.cpp, peak interpolation, and the model-mode match
of vbi::matchModes (src/core/signal/modal_identification.cpp)."""

import numpy as np

from . import InputError

# Relative tolerance of the mode match: the analysis node's default (parameter ~tolerance).
DEFAULT_TOLERANCE = 0.01


def check_filter_options(highpass, lowpass, order, fs, where):
    if not highpass > 0.0:
        raise InputError("--highpass %g Hz must be > 0" % highpass)
    if not lowpass > highpass:
        raise InputError("--lowpass %g Hz must be above --highpass %g Hz" % (lowpass, highpass))
    if not lowpass < 0.5 * fs:
        raise InputError("--lowpass %g Hz must be below the Nyquist frequency %g Hz of %s"
                         % (lowpass, 0.5 * fs, where))
    if not 1 <= order <= 16:
        raise InputError("--order %d must be in 1..16" % order)


def zero_phase(x, fs, cutoff, btype, order, what):
    """Butterworth second-order sections run forwards and backwards (scipy's sosfiltfilt)."""
    from scipy import signal
    sos = signal.butter(order, cutoff, btype=btype, fs=fs, output="sos")
    padlen = 3 * (2 * len(sos) + 1 - min(int((sos[:, 2] == 0).sum()), int((sos[:, 5] == 0).sum())))
    if len(x) <= padlen:
        raise InputError("%s has %d samples; the order-%d filter needs more than %d"
                         % (what, len(x), order, padlen))
    return signal.sosfiltfilt(sos, x)


def amplitude_spectrum(x, fs, pad_factor=4):
    """Single-sided amplitude spectrum as in src/core/signal/spectrum.cpp: mean removed, Hann window,
    zero padded to the next power of two >= pad_factor x length, scaled by 2/sum(window) so a
    sinusoid of amplitude A peaks near A."""
    n = len(x)
    nfft = 1
    while nfft < pad_factor * n:
        nfft *= 2
    w = 0.5 * (1.0 - np.cos(2.0 * np.pi * np.arange(n) / (n - 1)))
    spec = np.fft.rfft(w * (x - np.mean(x)), nfft)
    amp = 2.0 * np.abs(spec) / w.sum()
    amp[0] *= 0.5
    if nfft % 2 == 0:
        amp[-1] *= 0.5
    return np.arange(len(amp)) * fs / nfft, amp


def dominant_peak(freq, amp, fmin, fmax):
    """Largest local maximum in [fmin, fmax], frequency refined by a parabola on log amplitudes."""
    band = np.flatnonzero((freq >= fmin) & (freq <= fmax))
    band = band[(band > 0) & (band < len(amp) - 1)]
    if band.size == 0:
        return None
    local = band[(amp[band] >= amp[band - 1]) & (amp[band] >= amp[band + 1])]
    if local.size == 0:
        return None
    k = int(local[np.argmax(amp[local])])
    a, b, g = np.log(np.maximum(amp[k - 1:k + 2], 1e-300))
    den = a - 2.0 * b + g
    p = float(np.clip(0.5 * (a - g) / den, -0.5, 0.5)) if den != 0.0 else 0.0
    return (k + p) * (freq[1] - freq[0]), float(amp[k])


class ModeMatch:
    """A frequency matched with a model mode: index (0-based, -1 none), model frequency in Hz,
    relative error (f - f_model) / f_model and whether it is within the tolerance."""

    def __init__(self, frequency_hz):
        self.frequency_hz = frequency_hz
        self.model_index = -1
        self.model_frequency_hz = 0.0
        self.relative_error = 0.0
        self.within_tolerance = False


def match_mode(frequency_hz, model_hz, tolerance=DEFAULT_TOLERANCE, sensor_amplitudes=None):
    """The rule of vbi::matchModes, step by step: the nearest model frequency (relative
    distance, first of equals); then, given one amplitude per mode at the sensor and the nearest
    within the tolerance, the mode within the tolerance with the largest |amplitude| (strictly
    larger than the nearest's, so the nearest wins ties). Modes with f <= 0 are skipped."""
    r = ModeMatch(frequency_hz)
    model_hz = list(model_hz)
    amps = list(sensor_amplitudes) if sensor_amplitudes is not None else []
    use_amplitudes = len(amps) == len(model_hz) and len(model_hz) > 0
    best = float("inf")
    for i, f in enumerate(model_hz):
        if not f > 0.0:
            continue
        e = (frequency_hz - f) / f
        if abs(e) < abs(best):
            best, r.model_index = e, i
    if use_amplitudes and r.model_index >= 0 and abs(best) <= tolerance:
        largest = abs(amps[r.model_index])
        for i, f in enumerate(model_hz):
            if not f > 0.0:
                continue
            e = (frequency_hz - f) / f
            if abs(e) <= tolerance and abs(amps[i]) > largest:
                largest, best, r.model_index = abs(amps[i]), e, i
    if r.model_index >= 0:
        r.model_frequency_hz = model_hz[r.model_index]
        r.relative_error = best
        r.within_tolerance = abs(best) <= tolerance
    return r
