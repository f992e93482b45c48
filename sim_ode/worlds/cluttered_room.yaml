# An 8 m x 8 m room with furniture-sized boxes and cylinders scattered about; free lanes between
# them are 0.8-1.5 m wide. The robot starts near the south-west corner facing north-east.
name: cluttered_room
start: {x: -3.0, y: -3.0, theta_deg: 45}
walls:
  - {name: north_wall, from: [-4.05, 4.05],  to: [4.05, 4.05],  thickness: 0.1, height: 0.8}
  - {name: south_wall, from: [-4.05, -4.05], to: [4.05, -4.05], thickness: 0.1, height: 0.8}
  - {name: west_wall,  from: [-4.05, -4.05], to: [-4.05, 4.05], thickness: 0.1, height: 0.8}
  - {name: east_wall,  from: [4.05, -4.05],  to: [4.05, 4.05],  thickness: 0.1, height: 0.8}
boxes:
  - {name: desk,       center: [-1.0, -1.2], size: [1.2, 0.6, 0.75], yaw_deg: 20}
  - {name: shelf,      center: [2.5, -2.8],  size: [1.5, 0.4, 1.5]}
  - {name: crate_a,    center: [0.8, 0.6],   size: [0.5, 0.5, 0.5], yaw_deg: 35}
  - {name: crate_b,    center: [-2.4, 1.6],  size: [0.6, 0.6, 0.6]}
  - {name: sofa,       center: [1.5, 3.0],   size: [1.8, 0.8, 0.7]}
  - {name: cabinet,    center: [3.3, 0.8],   size: [0.5, 1.0, 1.2]}
cylinders:
  - {name: pillar,     center: [0.0, -3.0],  radius: 0.2,  height: 2.0}
  - {name: plant,      center: [-1.2, 2.8],  radius: 0.3,  height: 1.0}
  - {name: bin,        center: [2.2, -0.9],  radius: 0.25, height: 0.6}
  - {name: stool,      center: [-2.8, -0.4], radius: 0.2,  height: 0.5}
