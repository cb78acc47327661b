# One vehicle of a train, self-contained (SI units). Which fields are used depends on `type`;
# the others are 0. A rigid suspension is +Inf. Same fields as a scenario's train.vehicles entry.
string type                 # moving_force | moving_mass | sprung_mass | rigid_bar | suspended_car | railway_car
string name
float64 gap                 # m, from the previous vehicle's last axle to this vehicle's leading axle
float64 load                # N, moving_force
float64 mass                # kg, moving_mass
float64 body_mass           # kg
float64 body_pitch_inertia  # kg m^2
float64 wheel_mass          # kg
float64 suspension_stiffness  # N/m (+Inf: rigid)
float64 suspension_damping  # N s/m
float64 axle_spacing        # m, rigid_bar
float64[] axle_offsets      # m behind the leading axle, suspended_car
# railway_car
float64 car_body_mass
float64 car_body_pitch_inertia
float64 bogie_mass
float64 bogie_pitch_inertia
float64 wheelset_mass
float64 bogie_spacing
float64 primary_stiffness
float64 primary_damping
float64 secondary_stiffness
float64 secondary_damping
