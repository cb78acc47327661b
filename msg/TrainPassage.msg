# One scheduled passage of a train over the bridge, self-contained so a recorded bag can be
# replayed into a simulator without the scheduler's files.
Header header               # stamp: publication time
uint32 passage_id           # unique per scheduler run, increasing
string train_id             # name of the train (e.g. its entry in the train library)
float64 speed               # m/s, towards +x
time entry_time             # when the leading axle reaches the bridge start
VehicleDescription[] vehicles
