# Single-sided amplitude spectrum of a free-decay window (Hann window, zero-padded FFT).
Header header               # stamp: start of the window; frame_id: the sensor's frame
string sensor
uint32 passage_id
time window_start
time window_end
float64[] frequencies       # Hz
float64[] amplitudes        # units of the signal
