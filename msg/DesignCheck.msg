# The EN 1991-2 deck-acceleration check of one passage at one sensor (vbi_analysis, at the
# passage's FREE_DECAY_ENDED). Accelerations are magnitudes after the record's mean is taken off
# (the deck starts and ends at rest: gravity in the IMU's reading and any bias are the mean).
Header header                  # stamp: the record's last sample; frame_id: the sensor's frame
uint32 passage_id
string train_id
float64 speed                  # m/s, from the scheduler's TrainPassage (0 if it was not seen)
string sensor
float64 band_hz                # Hz, max(30 Hz, 1.5 f1, f3) from the model's eigenfrequencies
float64 peak_acceleration      # m/s^2, max |a| of the raw record
float64 peak_acceleration_band # m/s^2, max |a| low-passed to band_hz (Butterworth, zero phase)
time time_of_peak              # when the band-limited peak occurred
float64 limit                  # m/s^2, ~deck_acceleration_limit
bool passed                    # peak_acceleration_band <= limit
uint32 samples                 # samples in the record, ENTERED to FREE_DECAY_ENDED
string note                    # empty, or why the figures are special (e.g. too few samples)
