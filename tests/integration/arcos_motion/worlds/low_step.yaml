# A low step across the robot's way, 12 cm high: under the sonar beams (22 cm up), over the body's
# ground clearance (6 cm), so the robot only finds it by running into it. The room's walls are far.
name: low_step
start: {x: 0.0, y: 0.0, theta_deg: 0}
walls:
  - {name: north_wall, from: [-1.05, 3.05],  to: [5.05, 3.05],   thickness: 0.1, height: 0.8}
  - {name: south_wall, from: [-1.05, -3.05], to: [5.05, -3.05],  thickness: 0.1, height: 0.8}
  - {name: west_wall,  from: [-1.05, -3.05], to: [-1.05, 3.05],  thickness: 0.1, height: 0.8}
  - {name: east_wall,  from: [5.05, -3.05],  to: [5.05, 3.05],   thickness: 0.1, height: 0.8}
boxes:
  - {name: step, center: [1.5, 0.0], size: [0.3, 1.2, 0.12]}
