#include "sim_ode/ode_library.h"

#include <ode/ode.h>

#include <mutex>

namespace pmesh::sim {
namespace {
std::mutex g_mutex;
int g_users = 0;
}  // namespace

OdeLibrary::Handle::Handle() {
  std::lock_guard lock(g_mutex);
  if (g_users++ == 0) dInitODE2(0);
}

OdeLibrary::Handle::~Handle() {
  std::lock_guard lock(g_mutex);
  if (--g_users == 0) dCloseODE();
}

}  // namespace pmesh::sim
