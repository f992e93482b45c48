// SimTruthPublisher: the DDS side of the simulator's ground truth: turns the Simulation's truth
// into a SimTruth sample and writes it. Thin by design; the judging is TruthMonitor's.
#pragma once

#include "SimTruth.h"
#include "idl/runtime/participant.h"
#include "idl/runtime/writer.h"
#include "sim_ode/simulation.h"

namespace pmesh::sim {

// Fills a SimTruth sample from the simulation (contacts point into `contacts`, which must outlive
// the write).
void fill_sim_truth(const Simulation& sim, pmesh_SimTruth& out,
                    std::vector<pmesh_Contact>& contacts);

class SimTruthPublisher {
 public:
  explicit SimTruthPublisher(Participant& participant) : writer_(participant) {}
  void publish(const Simulation& sim);
  const Writer<pmesh_SimTruth>& writer() const { return writer_; }

 private:
  Writer<pmesh_SimTruth> writer_;
  std::vector<pmesh_Contact> contacts_;
};

}  // namespace pmesh::sim
