#include "core/nn/parameter_set.h"

#include <gtest/gtest.h>

namespace uavmarl::nn {
namespace {

TEST(ParameterSet, AddsZeroValueAndGradientOfTheGivenShape) {
  ParameterSet<float> params;
  Parameter<float>& w = params.add("actor/0/weight", 3, 2);
  EXPECT_EQ(w.value, Matrix<float>::Zero(3, 2));
  EXPECT_EQ(w.grad, Matrix<float>::Zero(3, 2));
  EXPECT_EQ(params.find("actor/0/weight"), &w);
  EXPECT_EQ(params.find("actor/0/bias"), nullptr);
  params.add("actor/0/bias", 3, 1);
  EXPECT_EQ(params.num_scalars(), 9);
}

TEST(ParameterSet, EntriesKeepTheirAddressWhenTheSetGrowsOrMoves) {
  ParameterSet<float> params;
  Parameter<float>* first = &params.add("a", 1, 1);
  for (int i = 0; i < 100; ++i) params.add(std::to_string(i), 1, 1);
  EXPECT_EQ(&params[0], first);
  ParameterSet<float> moved = std::move(params);
  EXPECT_EQ(&moved[0], first);
}

TEST(ParameterSet, RejectsDuplicateAndMalformedNames) {
  ParameterSet<double> params;
  params.add("w", 1, 1);
  EXPECT_THROW(params.add("w", 1, 1), std::invalid_argument);
  for (const char* bad : {"", "/w", "w/", "a//b", "a/./b", ".."}) {
    EXPECT_THROW(params.add(bad, 1, 1), std::invalid_argument) << bad;
  }
}

TEST(ParameterSet, ZeroGradClearsEveryGradient) {
  ParameterSet<double> params;
  params.add("a", 2, 2).grad.setOnes();
  params.add("b", 1, 3).grad.setOnes();
  params.zero_grad();
  EXPECT_EQ(params[0].grad.cwiseAbs().sum() + params[1].grad.cwiseAbs().sum(), 0.0);
}

TEST(ParameterSet, CopyValuesFromNeedsTheSameNamesAndShapes) {
  ParameterSet<float> learner;
  learner.add("w", 2, 2).value.setConstant(3.0f);
  ParameterSet<float> actor;
  actor.add("w", 2, 2);
  actor.copy_values_from(learner);
  EXPECT_EQ(actor[0].value, Matrix<float>::Constant(2, 2, 3.0f));

  ParameterSet<float> other_shape;
  other_shape.add("w", 2, 3);
  EXPECT_THROW(other_shape.copy_values_from(learner), std::invalid_argument);
  ParameterSet<float> other_name;
  other_name.add("v", 2, 2);
  EXPECT_THROW(other_name.copy_values_from(learner), std::invalid_argument);
}

}  // namespace
}  // namespace uavmarl::nn
