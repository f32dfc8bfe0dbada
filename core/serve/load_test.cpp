#include "core/serve/load_test.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <thread>

#include "core/serve/http_client.h"

namespace uavmarl {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::string_view kUrgencies[] = {"critical", "urgent", "standard"};

struct ConnectionResult {
  std::vector<double> get_ms;
  std::vector<double> post_ms;
  std::int64_t errors = 0;
  std::string first_error;
  std::int64_t accepted = 0;
  std::int64_t full = 0;
};

void note_error(ConnectionResult& r, const std::string& what) {
  if (r.errors++ == 0) r.first_error = what;
}

void drive(const LoadOptions& o, int connection, int requests, ConnectionResult& r) {
  r.get_ms.reserve(static_cast<size_t>(requests));
  r.post_ms.reserve(static_cast<size_t>(requests / std::max(o.post_every, 1) + 1));
  std::map<std::string, std::string> headers;
  if (!o.token.empty()) headers["Authorization"] = "Bearer " + o.token;
  try {
    HttpClient client(o.host, o.port);
    for (int i = 0; i < requests; ++i) {
      const bool is_post = o.post_every > 0 && !o.clinics.empty() && (i + 1) % o.post_every == 0;
      const auto start = Clock::now();
      HttpAnswer answer;
      if (is_post) {
        const size_t k = static_cast<size_t>(connection + i);
        const std::string body = "{\"clinic\": \"" + o.clinics[k % o.clinics.size()] +
                                 "\", \"urgency\": \"" + std::string(kUrgencies[k % 3]) + "\"}";
        answer = client.post("/api/requests", body, headers);
      } else {
        answer = client.get("/api/state");
      }
      const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
      (is_post ? r.post_ms : r.get_ms).push_back(ms);
      if (is_post && answer.status == 201) {
        ++r.accepted;
      } else if (is_post && answer.status == 409) {
        ++r.full;
      } else if (answer.status != 200 || answer.body.empty()) {
        note_error(r, std::to_string(answer.status) + " " + answer.body);
      }
    }
  } catch (const std::exception& e) {
    note_error(r, e.what());
  }
}

}  // namespace

LoadResult run_load(const LoadOptions& options) {
  std::vector<ConnectionResult> results(static_cast<size_t>(options.connections));
  std::vector<std::thread> threads;
  const auto start = Clock::now();
  for (int c = 0; c < options.connections; ++c) {
    // Requests split as evenly as they go; the first connections take the remainder.
    const int share = options.requests / options.connections +
                      (c < options.requests % options.connections ? 1 : 0);
    threads.emplace_back(drive, std::cref(options), c, share, std::ref(results[c]));
  }
  for (auto& t : threads) t.join();
  LoadResult total;
  total.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  for (const ConnectionResult& r : results) {
    total.get_ms.insert(total.get_ms.end(), r.get_ms.begin(), r.get_ms.end());
    total.post_ms.insert(total.post_ms.end(), r.post_ms.begin(), r.post_ms.end());
    if (r.errors > 0 && total.errors == 0) total.first_error = r.first_error;
    total.errors += r.errors;
    total.accepted += r.accepted;
    total.full += r.full;
  }
  return total;
}

double quantile(std::vector<double> samples, double q) {
  if (samples.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto rank = static_cast<size_t>(std::ceil(q * static_cast<double>(samples.size())));
  const size_t index = std::min(samples.size() - 1, rank == 0 ? 0 : rank - 1);
  std::nth_element(samples.begin(), samples.begin() + static_cast<long>(index), samples.end());
  return samples[index];
}

}  // namespace uavmarl
