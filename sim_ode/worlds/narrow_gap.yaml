# A 8 m x 4 m room divided at x = 4 by a wall with one gap 0.75 m wide (the P3-AT is 0.497 m
# wide): the robot starts in the west half facing the gap.
name: narrow_gap
start: {x: 1.0, y: 0.0, theta_deg: 0}
walls:
  - {name: north_wall,   from: [-0.05, 2.05],  to: [8.05, 2.05],  thickness: 0.1, height: 0.8}
  - {name: south_wall,   from: [-0.05, -2.05], to: [8.05, -2.05], thickness: 0.1, height: 0.8}
  - {name: west_wall,    from: [-0.05, -2.05], to: [-0.05, 2.05], thickness: 0.1, height: 0.8}
  - {name: east_wall,    from: [8.05, -2.05],  to: [8.05, 2.05],  thickness: 0.1, height: 0.8}
  - {name: divider_north, from: [4.0, 0.375],  to: [4.0, 2.0],    thickness: 0.2, height: 0.8}
  - {name: divider_south, from: [4.0, -2.0],   to: [4.0, -0.375], thickness: 0.2, height: 0.8}
