// BumpRings: the P3-AT's optional front and rear bump rings, five segments each across the
// robot's width. A contact of the body with an obstacle within a few centimetres of the front
// (rear) face presses the front (rear) segment its lateral position falls in; contacts along the
// sides press none. Segments are numbered from the robot's left to its right on both rings, the
// order ARIA's Bumpers action reads them in. What was pressed since the last take is reported,
// so a touch between two SIPs still shows in the next one.
#pragma once

#include <cstdint>
#include <vector>

#include "sim_ode/world.h"
#include "sim_ode/world_spec.h"

namespace pmesh::sim {

struct BumperGeometry {
  double body_length = 0.508;  // metres, the body box the contacts are on
  double body_width = 0.497;
  double face_depth = 0.06;  // how far back from a face a contact still presses its ring
  int segments = 5;
};

struct BumperState {
  uint8_t front = 0;  // bit i: segment i pressed (0 = leftmost)
  uint8_t rear = 0;
};

class BumpRings {
 public:
  explicit BumpRings(BumperGeometry geometry = {});

  // One physics step's body contacts (world frame), seen from the robot's true pose.
  void on_contacts(const std::vector<BodyContact>& contacts, const Pose2D& robot);

  // The segments pressed since the previous take.
  BumperState take();
  // Those pressed in the last step only.
  BumperState now() const { return now_; }

 private:
  BumperGeometry geometry_;
  BumperState now_;
  BumperState since_take_;
};

}  // namespace pmesh::sim
