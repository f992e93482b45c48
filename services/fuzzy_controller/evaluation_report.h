// The text `fuzzy-controller --eval` prints: the inputs, the two wheel speeds and the rules that
// fired, so a rule base can be checked by hand without DDS.
#pragma once

#include <string>

#include "services/fuzzy_controller/fuzzy_engine.h"

namespace pmesh::fuzzy {

std::string format_evaluation(const FuzzyEngine& engine, const EngineInputs& inputs,
                              const EngineResult& result);

}  // namespace pmesh::fuzzy
