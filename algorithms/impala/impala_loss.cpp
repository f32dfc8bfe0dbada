#include "algorithms/impala/impala_loss.h"

namespace uavmarl {

PolicyTerm impala_policy_term(double pg_advantage, double logp) {
  return {-logp * pg_advantage, -pg_advantage};
}

VtraceValueTerm vtrace_value_term(double value, double vs) {
  const double error = value - vs;
  return {0.5 * error * error, error};
}

}  // namespace uavmarl
