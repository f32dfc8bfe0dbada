// registry_for (cli/registry_setup.h) keeps one registry per process and loads the
// --plugin paths of every call, each once: a later call that names a plug-in gets it.
#include "cli/registry_setup.h"

#include <gtest/gtest.h>

#include <string>

namespace uavmarl::cli {
namespace {

std::string fixture(const std::string& name) {
  return std::string(UAVMARL_TEST_PLUGIN_DIR) + "/lib" + name + ".so";
}

TEST(RegistryFor, ALaterCallLoadsThePluginsItNamesOnce) {
  Registry& first = registry_for({"--quiet"});
  const size_t plugins_before = first.plugins().size();
  Registry& second = registry_for({"--plugin", fixture("extra_policy")});
  EXPECT_EQ(&first, &second);
  EXPECT_EQ(second.plugins().size(), plugins_before + 1);
  EXPECT_TRUE(second.has_policy("always-north"));
  // The same plug-in again, under another spelling of its path: not loaded twice (which
  // would be a duplicate registration).
  const std::string again =
      std::string(UAVMARL_TEST_PLUGIN_DIR) + "/./lib" + std::string("extra_policy") + ".so";
  Registry& third = registry_for({"--plugin", again});
  EXPECT_EQ(third.plugins().size(), plugins_before + 1);
}

}  // namespace
}  // namespace uavmarl::cli
