// OdeLibrary: ODE's process-wide initialisation (dInitODE2 / dCloseODE), done once however many
// worlds exist. Every World holds an OdeLibrary::Handle; the library closes with the last one.
#pragma once

namespace pmesh::sim {

class OdeLibrary {
 public:
  class Handle {
   public:
    Handle();
    ~Handle();
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
  };
};

}  // namespace pmesh::sim
