# For sip-bridge's integration test: a 6 m x 6 m room, the robot in the middle facing +x, and a
# box whose near face is 1.0 m in front of the front sonars (sonars 3 and 4 sit at x = 0.245 m,
# so the face is at x = 1.245 m). Sonars 3 and 4 must read 1 m; the side sonars see the walls
# about 2.9 m away. Behind the robot there are 3 m free to drive backwards.
name: box_ahead
start: {x: 0.0, y: 0.0, theta_deg: 0}
walls:
  - {name: north_wall, from: [-3.05, 3.05],  to: [3.05, 3.05],  thickness: 0.1, height: 0.8}
  - {name: south_wall, from: [-3.05, -3.05], to: [3.05, -3.05], thickness: 0.1, height: 0.8}
  - {name: west_wall,  from: [-3.05, -3.05], to: [-3.05, 3.05], thickness: 0.1, height: 0.8}
  - {name: east_wall,  from: [3.05, -3.05],  to: [3.05, 3.05],  thickness: 0.1, height: 0.8}
boxes:
  - {name: box_1m_ahead, center: [1.495, 0.0], size: [0.5, 1.0, 0.5]}
