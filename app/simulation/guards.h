// Plausibility guards: a run whose state has left what the model can describe stops with
// end_reason "implausible" and a message naming the body or element, instead of integrating on
// to a "successful" end (a body 23 m under the floor was once reported as time_limit). The bounds
// are the scenario's <guards> (docs/scenarios.md; defaults and reasons in docs/reliability.md).
// Also the load-time refusal of runs whose cost runs away (rows, feedback sampling).
#pragma once

#include <optional>
#include <string>

#include "Simbody.h"
#include "app/model/model.h"

namespace spine {

class PlausibilityGuards {
 public:
  explicit PlausibilityGuards(const Model& model);
  // The first bound the state (realized to Velocity) violates, as a sentence naming the body or
  // element, the value and the bound with its <guards> attribute; nullopt when all hold.
  std::optional<std::string> check(const SimTK::State& s) const;
  // True once `wallSeconds` exceeds <guards wall_time> (never when it is 0).
  bool wallTimeExceeded(double wallSeconds) const;

 private:
  const Model& m_model;
  GuardSettings m_g;
};

// Rows of timeseries.csv a run may write at most: output rows over the time stop (settling
// included), or -1 without a time stop.
double expectedRows(const Scenario& sc);
// Throws std::invalid_argument when the scenario's cost runs away before it starts: more rows
// than <guards max_rows>, or a feedback delay > 0 below <guards min_feedback_delay> (its history
// is sampled every delay/4). The message names the attributes to change.
void refuseRunawayCost(const Scenario& sc);

}  // namespace spine
