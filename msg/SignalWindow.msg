# A stretch of a sensor stream, uniformly sampled (e.g. a filtered free-decay window).
Header header               # stamp: time of the first sample; frame_id: the sensor's frame
string sensor
string quantity             # velocity (m/s) | acceleration (m/s^2), and the filter applied
uint32 passage_id
float64 sample_rate         # Hz
float64[] samples
