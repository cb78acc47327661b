# A small 3D bridge for the tests of the simulator node's 3D model (solid_bridge.test, the core's
# SolidBridgeSnapshot tests): the 12 m box girder of test/core/monitoring/solid_stepping_test.cpp
# (about 15 Hz first vertical bending, 3 672 DOFs), one centred track on 25 m approaches, stepped
# reduced (modal, 120 Hz) as config/solid/paper_case_study_3d.yaml is. Set-up well under a second.
name: small_bridge_3d
description: "12 m single-span box girder, one track, reduced 3D model"
model: 3d
gravity: 9.81
time: {dt: 0.002, duration: auto, free_decay: 2.5}
integrator: {type: hht_alpha, alpha: -0.05}
eigen_analysis: {modes: 8}
# The vertical-plane description every scenario carries (not stepped here).
structure:
  lines:
    - {name: rail, x_start: -30.0, length: 80.0, element_length: 0.5, E: 2.0e11,
       I: 6.434e-5, density: 7850, area: 0.01528}
  springs:
    - {line: rail, x: -30.0, x_end: 50.0, spacing: 0.5, stiffness: 7.0e7}
track: {rail_line: rail, bridge_start: 0.0, bridge_end: 12.0}
train:
  speed: 20.0
  first_axle_x: -1.0
  vehicles:
    - {type: sprung_mass, body_mass: 20000, wheel_mass: 1500, suspension_stiffness: 2.0e6,
       suspension_damping: 2.0e4}
sensors:
  - {name: A2, line: rail, x: 6.0}                        # deck top, midspan, y = 0
  - {name: A2_lateral, line: rail, x: 6.0, direction: lateral}
  - {name: quarter, line: rail, x: 3.0, y: 1.5}           # the deck node nearest (3, 1.5)
solid_bridge:
  spans: [12.0]
  tracks: [0.0]
  element_size: 1.5
  girder: {depth: 1.5, top_width: 6.0, bottom_width: 3.0, top_slab_thickness: 0.3,
           bottom_slab_thickness: 0.3, web_thickness: 0.4, diaphragm_length: 0.5}
  rails: {approach_length: 25.0}
  bearings: {width: 0.4, length: 0.4}
  rayleigh_damping: {zeta: 0.02, f1: 5.0, f2: 40.0}
  reduction: {method: modal, cutoff_hz: 120}
