# Drawn by hand for the regression-safety preset (presets/avoid-regression/README.md). The robot
# starts with a wall 0.6 m ahead, a box near its front left (so the turn hold turns right) and a
# box 8 cm beside the rear half of its left side, which only the rear ring sees and into which a
# right turn in place swings the rear-left corner.
name: turn_beside_box
gravity: [0, 0, -9.81]
floor: {friction: 1}
start: {x: 0, y: 0, theta_deg: 0}
walls:
  - {name: ahead, from: [0.9, -2], to: [0.9, 2], thickness: 0.1, height: 0.8}
  - {name: left, from: [-3, 2], to: [0.9, 2], thickness: 0.1, height: 0.8}
  - {name: right, from: [-3, -2], to: [0.9, -2], thickness: 0.1, height: 0.8}
  - {name: back, from: [-3, -2], to: [-3, 2], thickness: 0.1, height: 0.8}
boxes:
  - {name: front_left, center: [0.15, 0.62], size: [0.2, 0.2, 0.6], yaw_deg: 0}
  - {name: rear_left, center: [-0.2, 0.38], size: [0.2, 0.1, 0.6], yaw_deg: 0}
