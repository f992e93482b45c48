#include "sim_ode/sim_truth_publisher.h"

#include <algorithm>
#include <span>

#include "idl/runtime/idl_fields.h"

namespace pmesh::sim {

void fill_sim_truth(const Simulation& sim, pmesh_SimTruth& out,
                    std::vector<pmesh_Contact>& contacts) {
  const TruthState t = sim.truth_state();
  out.sim_time_s = t.time_s;
  out.x_m = t.pose.x;
  out.y_m = t.pose.y;
  out.theta_rad = t.pose.theta;
  out.vx_mps = static_cast<float>(t.vx);
  out.vy_mps = static_cast<float>(t.vy);
  out.v_mps = static_cast<float>(t.forward_speed);
  out.omega_radps = static_cast<float>(t.yaw_rate);
  out.clearance_m = static_cast<float>(t.clearance);
  out.distance_travelled_m = static_cast<float>(t.distance_travelled);
  out.collision_count = t.collisions;
  out.in_contact = t.in_contact;
  out.front_obstacle = t.front_distance.has_value();
  out.front_distance_m = static_cast<float>(t.front_distance.value_or(0));
  contacts.clear();
  for (const auto& c : sim.truth().contacts()) {
    if (contacts.size() >= 16) break;  // the IDL bound
    pmesh_Contact pc{};
    pc.x_m = static_cast<float>(c.x);
    pc.y_m = static_cast<float>(c.y);
    set_text(pc.obstacle, c.obstacle);
    contacts.push_back(pc);
  }
  borrow_into(out.contacts, std::span(contacts));
}

void SimTruthPublisher::publish(const Simulation& sim) {
  pmesh_SimTruth sample{};
  fill_sim_truth(sim, sample, contacts_);
  writer_.write(sample);
}

}  // namespace pmesh::sim
