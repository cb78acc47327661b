# The model's lowest eigenfrequencies (latched).
Header header
float64[] frequencies       # Hz, ascending
string[] descriptions       # one per mode, e.g. "vertical bending, 1 half-wave"
