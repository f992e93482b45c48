// The per-run metrics file the experiment runner reads: a RunSummary as one JSON object, every
// key naming its unit (_s, _m, _mps, _ms, _bytes; shares are 0..1).
#pragma once

#include <string>

#include "deploy/experiments/probe/run_metrics.h"

namespace pmesh::probe {

std::string to_json(const RunSummary& summary);

// Writes `text` to `path` through a temporary file and a rename, so that a reader never sees
// half a file. Throws std::runtime_error naming the path.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace pmesh::probe
