# The life of a passage, as seen by the simulator.
uint8 SCHEDULED=0           # accepted, waiting for its entry time
uint8 ENTERED=1             # leading axle on the bridge
uint8 LEFT=2                # last axle off the bridge: free decay starts
uint8 FREE_DECAY_ENDED=3    # the free-decay period after LEFT has elapsed
uint8 REFUSED=4             # not accepted (detail says why)
uint8 INTERRUPTED=5         # lost (e.g. the simulator restarted); its windows are not valid
Header header               # stamp: simulated time of the event
uint32 passage_id
string train_id
uint8 event
string detail
