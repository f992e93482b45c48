# An indoor corridor like the published test: 2 m wide (inner faces at y = +-1), 12 m long, with
# obstacles staggered left and right so a robot driving along +x has to weave between them.
name: corridor
gravity: [0, 0, -9.81]
floor: {friction: 1.0}
start: {x: 0.7, y: 0.0, theta_deg: 0}
walls:
  - {name: left_wall,  from: [0, 1.05],   to: [12, 1.05],  thickness: 0.1, height: 0.8}
  - {name: right_wall, from: [0, -1.05],  to: [12, -1.05], thickness: 0.1, height: 0.8}
  - {name: start_wall, from: [-0.05, -1.1], to: [-0.05, 1.1], thickness: 0.1, height: 0.8}
  - {name: end_wall,   from: [12.05, -1.1], to: [12.05, 1.1], thickness: 0.1, height: 0.8}
boxes:
  - {name: cabinet,    center: [3.0, 0.6],   size: [0.5, 0.8, 0.9]}
  - {name: crate,      center: [8.0, 0.55],  size: [0.6, 0.7, 0.6], yaw_deg: 10}
  - {name: trolley,    center: [10.2, -0.6], size: [0.5, 0.8, 0.7]}
cylinders:
  - {name: bin,        center: [5.5, -0.6],  radius: 0.25, height: 0.6}
