// The Host, Origin and Content-Type rules against other sites (core/serve/request_guard.h).
#include "core/serve/request_guard.h"

#include <gtest/gtest.h>

namespace uavmarl {
namespace {

const ServedSite kLoopback{"127.0.0.1", 8080, {}};

TEST(RequestGuard, HostMustNameThisServer) {
  // Any port: an SSH tunnel or a container's port mapping sends the browser's local one.
  for (const char* host : {"", "127.0.0.1", "127.0.0.1:8080", "localhost:8080", "LocalHost",
                           "[::1]:8080", "127.1.2.3:8080", "localhost:9000", "127.0.0.1:8081"}) {
    EXPECT_FALSE(host_problem(kLoopback, host)) << host;
  }
  for (const char* host : {"evil.example", "evil.example:8080", "localhost.evil", "10.0.0.1:8080",
                           "[::1", "127.0.0.1:", "127.0.0.1:x", ":8080"}) {
    EXPECT_TRUE(host_problem(kLoopback, host)) << host;
  }
}

TEST(RequestGuard, TheServedAddressAndAllowedNamesAreAccepted) {
  const ServedSite lan{"192.168.1.5", 80, host_list(" Ops.Example , other.example")};
  EXPECT_FALSE(host_problem(lan, "192.168.1.5"));
  EXPECT_FALSE(host_problem(lan, "ops.example"));
  EXPECT_FALSE(origin_problem(lan, "http://ops.example"));  // port 80 by default
  EXPECT_TRUE(host_problem(lan, "192.168.1.6"));
  const ServedSite every{"0.0.0.0", 8080, {}};
  EXPECT_FALSE(host_problem(every, "10.1.2.3:8080"));  // an address: no rebinding there
  EXPECT_TRUE(host_problem(every, "rebind.example:8080"));
}

TEST(RequestGuard, OriginMustBeThisServersPage) {
  EXPECT_FALSE(origin_problem(kLoopback, ""));
  EXPECT_FALSE(origin_problem(kLoopback, "http://127.0.0.1:8080"));
  EXPECT_FALSE(origin_problem(kLoopback, "http://localhost:8080"));
  EXPECT_FALSE(origin_problem(kLoopback, "http://localhost:8080", "localhost:8080"));
  for (const char* origin : {"null", "http://evil.example", "http://127.0.0.1:3000",
                             "https://127.0.0.1:8080", "http://127.0.0.1", "file://"}) {
    EXPECT_TRUE(origin_problem(kLoopback, origin)) << origin;
    EXPECT_TRUE(origin_problem(kLoopback, origin, "127.0.0.1:8080")) << origin;
  }
}

// Through `ssh -L 9000:127.0.0.1:8080`, the page is http://localhost:9000 and its requests
// carry Host localhost:9000 and Origin http://localhost:9000: the same origin, accepted.
// Another page on that machine (another port or name) is still another site.
TEST(RequestGuard, ATunnelledPageIsItsOwnRequestsOrigin) {
  EXPECT_FALSE(host_problem(kLoopback, "localhost:9000"));
  EXPECT_FALSE(origin_problem(kLoopback, "http://localhost:9000", "localhost:9000"));
  EXPECT_TRUE(origin_problem(kLoopback, "http://localhost:3000", "localhost:9000"));
  EXPECT_TRUE(origin_problem(kLoopback, "http://127.0.0.1:9000", "localhost:9000"));
  EXPECT_TRUE(origin_problem(kLoopback, "http://localhost:9000", "localhost:8080"));
}

TEST(RequestGuard, JsonMediaType) {
  EXPECT_TRUE(is_json_media_type("application/json"));
  EXPECT_TRUE(is_json_media_type("Application/JSON; charset=utf-8"));
  EXPECT_FALSE(is_json_media_type(""));
  EXPECT_FALSE(is_json_media_type("text/plain"));
  EXPECT_FALSE(is_json_media_type("application/x-www-form-urlencoded"));
  EXPECT_FALSE(is_json_media_type("application/json-patch+json"));
}

}  // namespace
}  // namespace uavmarl
