# What a monitoring engineer looks at besides the sensor streams, at one instant of the
# simulation (SI units; REP-103: x along the track, z up). Published on `state` at the
# simulator's ~state_rate, while someone subscribes.
Header header                    # stamp: the simulated instant (as the samples'); frame_id: the bridge frame
string[] sensor_names            # the scenario's sensors, in order
float64[] sensor_displacement    # m, positive up, at each sensor (no noise)
uint32[] wheel_passage_id        # per wheel on the model: its passage (0: the scenario's own train)
float64[] wheel_position         # m along the rail line (x of the bridge frame)
float64[] wheel_contact_force    # N, wheel-rail contact force, compression > 0
