# A 6 m x 6 m room with nothing in it; the robot starts in the middle facing +x.
name: empty_room
start: {x: 0.0, y: 0.0, theta_deg: 0}
walls:
  - {name: north_wall, from: [-3.05, 3.05],  to: [3.05, 3.05],   thickness: 0.1, height: 0.8}
  - {name: south_wall, from: [-3.05, -3.05], to: [3.05, -3.05],  thickness: 0.1, height: 0.8}
  - {name: west_wall,  from: [-3.05, -3.05], to: [-3.05, 3.05],  thickness: 0.1, height: 0.8}
  - {name: east_wall,  from: [3.05, -3.05],  to: [3.05, 3.05],   thickness: 0.1, height: 0.8}
