// TruthMonitor: judges a run from the simulator's ground truth: the clearance between the
// robot's footprint and the nearest obstacle (2D, on the footprints), the distance travelled,
// and collisions, counted as distinct contact episodes of the body with an obstacle or wall (the
// floor never counts): contact with an obstacle that the body has not touched for the debounce
// time starts a new one. Moving obstacles count too, where they are at the time.
#pragma once

#include <string>
#include <vector>

#include "sim_ode/geometry2d.h"
#include "sim_ode/mover_path.h"
#include "sim_ode/world.h"
#include "sim_ode/world_spec.h"

namespace pmesh::sim {

// The clearance reported in a world with no obstacle at all.
constexpr double kNoObstacleClearance = 1000.0;

struct CollisionEvent {
  double time_s = 0;
  double x = 0, y = 0;  // first contact point, world frame
  std::string obstacle;
  bool moving = false;  // a moving obstacle (counted whoever hit whom)
};

struct TruthConfig {
  double footprint_length = 0.508;  // the P3-AT's body
  double footprint_width = 0.497;
  double episode_debounce_s = 0.25;
};

class TruthMonitor {
 public:
  TruthMonitor(const WorldSpec& spec, TruthConfig config = {});

  // Called every physics step with that step's body contacts.
  void on_contacts(double sim_time_s, const std::vector<BodyContact>& contacts,
                   const std::vector<std::string>& obstacle_names);
  // Where the moving obstacles are now (World::mover_states(), in WorldSpec::movers order), for
  // the clearance; until called they stand at the start of their paths.
  void set_mover_states(const std::vector<MoverState>& states);
  // Called with the true pose; accumulates distance and refreshes the clearance.
  void on_pose(const Pose2D& pose);

  // Distance from the footprint at `pose` to the nearest obstacle; `nearest` gets its name.
  double clearance_at(const Pose2D& pose, std::string* nearest = nullptr) const;

  double clearance() const { return clearance_; }
  double min_clearance() const { return min_clearance_; }
  const std::string& nearest_obstacle() const { return nearest_; }
  double distance_travelled() const { return distance_; }
  uint32_t collision_count() const { return static_cast<uint32_t>(collisions_.size()); }
  uint32_t moving_collision_count() const { return moving_collisions_; }
  const std::vector<CollisionEvent>& collisions() const { return collisions_; }
  // The contacts of the latest step, with names.
  struct NamedContact {
    double x, y;
    std::string obstacle;
  };
  const std::vector<NamedContact>& contacts() const { return current_; }
  bool in_contact() const { return !current_.empty(); }

 private:
  TruthConfig config_;
  std::vector<OrientedRect> rects_;
  std::vector<std::string> rect_names_;
  std::vector<Circle> circles_;
  std::vector<std::string> circle_names_;
  std::vector<MoverSpec> movers_;
  std::vector<MoverState> mover_states_;
  size_t first_mover_ = 0;  // obstacle index of the first mover (statics come first)
  uint32_t moving_collisions_ = 0;
  std::vector<double> last_touch_;  // per obstacle index, simulated time; < 0 never
  std::vector<CollisionEvent> collisions_;
  std::vector<NamedContact> current_;
  bool have_pose_ = false;
  Pose2D last_pose_;
  double distance_ = 0;
  double clearance_ = 0;
  double min_clearance_ = 1e9;
  std::string nearest_;
};

}  // namespace pmesh::sim
