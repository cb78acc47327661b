# The test train of Dong et al. (2023), section 4 and Table 2: four cars with four wheels each,
# modelled as in the paper: a suspended carriage (rigid body, bounce and pitch) resting on its
# wheels through a spring-dashpot per wheel; rigid wheel-rail contact.
#
# From Table 2: car body 10 000-11 700 kg, wheel mass 675 kg, suspension 1.4e6 N/m and
# 3e4 N s/m, 16 wheels, first wheel at -11 m and last at -77.45 m: the wheels span 66.45 m.
# Not in the text, chosen (easy to change):
# - the axle layout within each car: a city-railway car with 2.3 m bogie wheelbase and 12.6 m
#   between bogie centres (axles at 0, 2.3, 12.6, 14.9 m), and 2.2833 m between the last axle of
#   a car and the first of the next, so that 4 x 14.9 + 3 x 2.2833 = 66.45 m as in Table 2;
# - which car is heavier: the two end (motor) cars at 11 700 kg, the middle ones at 10 000 kg;
# - car-body pitch inertia m (L^2 + h^2) / 12 for a 19 m long, 3.8 m high body:
#   11 700 kg -> 3.66e5 kg m^2, 10 000 kg -> 3.13e5 kg m^2.
description: "4-car, 16-wheel test train of the paper's case study (Table 2)"
# m: the length after which the axle pattern repeats (14.9 + 2.2833), the D of the resonance
# speeds v = f D / k that vbi_sweep reports for this train.
coach_length: 17.18333333333
vehicles:
  - name: car1
    type: suspended_car
    body_mass: 11700            # kg
    pitch_inertia: 3.66e5       # kg m^2
    wheel_mass: 675             # kg, each
    axle_offsets: [0.0, 2.3, 12.6, 14.9]   # m behind the car's leading axle
    suspension_stiffness: 1.4e6 # N/m, per wheel
    suspension_damping: 3.0e4   # N s/m, per wheel
  - name: car2
    type: suspended_car
    gap: 2.28333333333          # m from car1's last axle
    body_mass: 10000
    pitch_inertia: 3.13e5
    wheel_mass: 675
    axle_offsets: [0.0, 2.3, 12.6, 14.9]
    suspension_stiffness: 1.4e6
    suspension_damping: 3.0e4
  - name: car3
    type: suspended_car
    gap: 2.28333333333
    body_mass: 10000
    pitch_inertia: 3.13e5
    wheel_mass: 675
    axle_offsets: [0.0, 2.3, 12.6, 14.9]
    suspension_stiffness: 1.4e6
    suspension_damping: 3.0e4
  - name: car4
    type: suspended_car
    gap: 2.28333333333
    body_mass: 11700
    pitch_inertia: 3.66e5
    wheel_mass: 675
    axle_offsets: [0.0, 2.3, 12.6, 14.9]
    suspension_stiffness: 1.4e6
    suspension_damping: 3.0e4
