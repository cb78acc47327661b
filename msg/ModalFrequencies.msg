# The model's lowest eigenfrequencies (latched).
Header header
float64[] frequencies       # Hz, ascending
string[] descriptions       # one per mode, e.g. "vertical bending, 1 half-wave"
string[] sensor_names       # the simulator's sensors
float64[] sensor_amplitudes # mass-normalised mode shape at each sensor, mode-major:
                            # [mode 0: sensor 0, sensor 1, ...; mode 1: ...] (m per sqrt(kg))
