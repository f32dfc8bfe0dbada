// An algorithm registers with its own key section (core/algorithm.h, key_section): the
// registry refuses one that declares a key elsewhere, names no section, or takes a
// section the product's own keys use; the built-ins each have theirs.
#include <gtest/gtest.h>

#include <string>

#include "core/config/schema.h"
#include "core/error.h"
#include "core/registry.h"

namespace uavmarl {
namespace {

AlgorithmEntry entry_declaring(std::string section, std::string key) {
  return {.name = "demo",
          .description = "a demo",
          .key_section = std::move(section),
          .declare_keys = [key](config::Schema& schema) {
            schema.add(config::real_key(key, 1.0, "", "x"));
          }};
}

std::string refusal(AlgorithmEntry entry) {
  Registry registry;
  try {
    registry.add_algorithm(std::move(entry));
  } catch (const UsageError& error) {
    return error.what();
  }
  return "";
}

TEST(RegistrySections, AnAlgorithmsKeysLieInItsOwnSection) {
  EXPECT_EQ(refusal(entry_declaring("demo", "demo.lr")), "");
  EXPECT_NE(refusal(entry_declaring("demo", "ppo.lr"))
                .find("declares 'ppo.lr' outside its key "
                      "section 'demo'"),
            std::string::npos);
  EXPECT_NE(refusal(entry_declaring("", "demo.lr")).find("names no key section"),
            std::string::npos);
  EXPECT_NE(refusal(entry_declaring("train", "train.lr")).find("uavmarl's own keys"),
            std::string::npos);
  EXPECT_NE(refusal(entry_declaring("reward", "reward.bonus")).find("uavmarl's own keys"),
            std::string::npos);  // an environment section too
}

}  // namespace
}  // namespace uavmarl
