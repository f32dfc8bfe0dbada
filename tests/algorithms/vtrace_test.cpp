// V-trace against values worked out by hand, with a termination and a truncation inside
// the fragment.
#include "algorithms/common/vtrace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace uavmarl {
namespace {

struct Fragment {
  std::vector<float> mu, pi, r, v, next;
  std::vector<uint8_t> terminated, end;
  VtraceInputs inputs() const { return {mu, pi, r, v, next, terminated, end}; }
};

TEST(Vtrace, OnPolicyIsTheDiscountedReturn) {
  // rho = 1 everywhere: vs is the n-step return bootstrapped with V_T = 4.
  // gamma 0.5: vs1 = 1 + 0.5*4 = 3; vs0 = 2 + 0.5*3 = 3.5.
  Fragment f{{-1, -1}, {-1, -1}, {2, 1}, {0, 0}, {0, 4}, {0, 0}, {0, 0}};
  std::vector<float> vs(2), pg(2);
  compute_vtrace(f.inputs(), 0.5, vs, pg);
  EXPECT_FLOAT_EQ(vs[1], 3.0f);
  EXPECT_FLOAT_EQ(vs[0], 3.5f);
  // pg_adv_t = r_t + g vs_{t+1} - V_t: pg0 = 2 + 0.5*3 = 3.5; pg1 = 1 + 0.5*4 = 3.
  EXPECT_FLOAT_EQ(pg[0], 3.5f);
  EXPECT_FLOAT_EQ(pg[1], 3.0f);
}

TEST(Vtrace, ImportanceRatiosAreTruncatedAtOne) {
  // Step 0: rho = e^{ln 0.5} = 0.5; step 1: rho = 2 -> clipped to 1. gamma 1, V = 1.
  Fragment f{{0, 0}, {std::log(0.5f), std::log(2.0f)}, {1, 1}, {1, 1}, {1, 3}, {0, 0}, {0, 0}};
  std::vector<float> vs(2), pg(2);
  compute_vtrace(f.inputs(), 1.0, vs, pg);
  // delta1 = 1*(1 + 3 - 1) = 3 -> vs1 = 4.
  EXPECT_NEAR(vs[1], 4.0, 1e-6);
  // delta0 = 0.5*(1 + 1 - 1) = 0.5; (vs-V)0 = 0.5 + 1*0.5*3 = 2 -> vs0 = 3.
  EXPECT_NEAR(vs[0], 3.0, 1e-6);
  // pg0 = 0.5*(1 + vs1 - 1) = 0.5*4 = 2; pg1 = 1*(1 + 3 - 1) = 3.
  EXPECT_NEAR(pg[0], 2.0, 1e-6);
  EXPECT_NEAR(pg[1], 3.0, 1e-6);
}

TEST(Vtrace, TerminationInsideTheFragmentCutsTheBootstrap) {
  // Step 0 terminates; step 1 is a new episode bootstrapped with 10. gamma 0.9, rho 1.
  Fragment f{{0, 0}, {0, 0}, {5, 1}, {2, 0}, {7, 10}, {1, 0}, {1, 0}};
  std::vector<float> vs(2), pg(2);
  compute_vtrace(f.inputs(), 0.9, vs, pg);
  EXPECT_NEAR(vs[0], 5.0, 1e-6);   // r only: g_0 = 0, nothing from the next episode
  EXPECT_NEAR(pg[0], 3.0, 1e-6);   // 5 - 2
  EXPECT_NEAR(vs[1], 10.0, 1e-5);  // 1 + 0.9*10
}

TEST(Vtrace, TruncationInsideTheFragmentBootstrapsFromTheFinalObservation) {
  // Step 0 times out (final observation worth 6); step 1 starts a new episode whose
  // values must not leak back. gamma 0.5, rho 1, V0 = 1.
  Fragment f{{0, 0}, {0, 0}, {1, 100}, {1, 0}, {6, 0}, {0, 0}, {1, 0}};
  std::vector<float> vs(2), pg(2);
  compute_vtrace(f.inputs(), 0.5, vs, pg);
  EXPECT_NEAR(vs[0], 4.0, 1e-6);  // 1 + 0.5*6
  EXPECT_NEAR(pg[0], 3.0, 1e-6);  // 1 + 0.5*6 - 1
}

}  // namespace
}  // namespace uavmarl
