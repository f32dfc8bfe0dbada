// `uavmarl bench osm` end to end, on a small synthetic extract (the figures are the
// README's, measured with the default million nodes).
#include <gtest/gtest.h>

#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

using test::run_uavmarl;

TEST(OsmBench, PrintsTheImportTimeOfBothFormats) {
  const auto r = run_uavmarl("bench osm --bench.osm_nodes 20000 --repeats 1 --threads 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("osm_import_xml"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("osm_import_pbf"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace uavmarl
