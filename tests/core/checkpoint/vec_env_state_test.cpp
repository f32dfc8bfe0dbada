// save_vec_env_state / load_vec_env_state: a VecEnv restored from a checkpoint group steps
// bit for bit as the saved one would have, across later episode resets, whenever it was
// saved (step 0, mid-episode, right after an episode ended) and whatever the restored
// VecEnv did before; a group from another run is a UsageError naming both sides, a
// damaged one a RunError, and neither changes the VecEnv.
#include "core/checkpoint/vec_env_state.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstring>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/io/array.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "tests/core/env/env_test_helpers.h"
#include "tests/support/scratch_dir.h"

namespace uavmarl {
namespace {

using test::ScratchDir;

constexpr int kEnvs = 3;
constexpr int kFleet = 4;
constexpr uint64_t kSeed = 7;

// Brussels, busy, short episodes that end both ways (success after 3 deliveries, or
// truncation), with relay so that the knowledge matrix matters.
EnvConfig short_config(int fleet = kFleet) {
  EnvConfig c;
  c.fleet_size = fleet;
  c.arrival_rate = 0.4;
  c.comm_relay = true;
  c.tasks_to_complete = 3;
  c.max_steps = 29;
  return c;
}

VecEnv make_vec(const EnvConfig& c = short_config(), int envs = kEnvs, uint64_t seed = kSeed) {
  VecEnv vec(c, Scenario::load(c), envs, seed);
  vec.reset();
  return vec;
}

// Mostly the seek heuristic (so tasks are picked up, held late and delivered), some
// random moves; computed from `vec` alone so both VecEnvs get the same actions.
void choose_actions(const VecEnv& vec, Rng& rng, std::vector<int8_t>& actions) {
  for (int k = 0; k < vec.num_envs(); ++k) {
    std::span<int8_t> mine{actions.data() + k * vec.fleet_size(),
                           static_cast<size_t>(vec.fleet_size())};
    envtest::seek_policy(vec.env(k), mine);
    for (auto& a : mine) {
      if (rng.bernoulli(0.3)) a = static_cast<int8_t>(rng.below(kActionCount));
    }
  }
}

struct Counts {
  int terminated = 0;
  int truncated = 0;
};

Counts run(VecEnv& vec, Rng& rng, int steps) {
  std::vector<int8_t> actions(vec.agents());
  Counts counts;
  for (int s = 0; s < steps; ++s) {
    choose_actions(vec, rng, actions);
    vec.step(actions);
    for (int k = 0; k < vec.num_envs(); ++k) {
      counts.terminated += vec.terminated()[k];
      counts.truncated += vec.truncated()[k];
    }
  }
  return counts;
}

template <class T>
bool same_bits(std::span<const T> a, std::span<const T> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size_bytes()) == 0;
}

std::vector<double> metric_fields(const EpisodeMetrics& m) {
  std::vector<double> f = {static_cast<double>(m.seed),
                           static_cast<double>(m.success),
                           static_cast<double>(m.terminated),
                           static_cast<double>(m.truncated),
                           static_cast<double>(m.steps),
                           m.mission_time_s,
                           static_cast<double>(m.tasks_created),
                           static_cast<double>(m.tasks_dropped),
                           static_cast<double>(m.restocks_created),
                           static_cast<double>(m.delivered),
                           static_cast<double>(m.delivered_on_time),
                           static_cast<double>(m.delivered_late),
                           static_cast<double>(m.expired),
                           static_cast<double>(m.active_at_end),
                           static_cast<double>(m.deaths),
                           static_cast<double>(m.on_time_feasible),
                           static_cast<double>(m.latency_steps_sum),
                           m.episode_return,
                           m.distance_km,
                           m.energy_wh,
                           static_cast<double>(m.conflicts),
                           static_cast<double>(m.comm_contacts)};
  for (int u = 0; u < kUrgencyCount; ++u) {
    f.push_back(m.created_by_urgency[u]);
    f.push_back(m.on_time_by_urgency[u]);
  }
  return f;
}

// Steps both with the same actions, requiring the same bits at every step; counts the
// episodes that ended on the way.
void expect_same_future(VecEnv& original, VecEnv& restored, Rng& rng, int steps, Counts& counts) {
  EXPECT_TRUE(same_bits<float>(original.observations(), restored.observations()))
      << "observations right after the load";
  std::vector<int8_t> actions(original.agents());
  const size_t block = static_cast<size_t>(original.fleet_size()) * original.observation_size();
  for (int s = 0; s < steps; ++s) {
    choose_actions(original, rng, actions);
    original.step(actions);
    restored.step(actions);
    SCOPED_TRACE("step " + std::to_string(s) + " after the load");
    ASSERT_TRUE(same_bits<float>(original.observations(), restored.observations()));
    ASSERT_TRUE(same_bits<float>(original.rewards(), restored.rewards()));
    ASSERT_TRUE(same_bits<uint8_t>(original.terminated(), restored.terminated()));
    ASSERT_TRUE(same_bits<uint8_t>(original.truncated(), restored.truncated()));
    for (int k = 0; k < original.num_envs(); ++k) {
      ASSERT_TRUE(same_bits<double>(metric_fields(original.env(k).metrics()),
                                    metric_fields(restored.env(k).metrics())))
          << "metrics so far of environment " << k;
      if (!original.terminated()[k] && !original.truncated()[k]) continue;
      counts.terminated += original.terminated()[k];
      counts.truncated += original.truncated()[k];
      ASSERT_TRUE(same_bits<float>(original.final_observations().subspan(k * block, block),
                                   restored.final_observations().subspan(k * block, block)));
      const auto a = metric_fields(original.finished_metrics(k));
      const auto b = metric_fields(restored.finished_metrics(k));
      ASSERT_TRUE(same_bits<double>(a, b)) << "finished metrics of environment " << k;
    }
  }
}

void save(const std::filesystem::path& path, const VecEnv& vec) {
  h5::File file = h5::File::create(path);
  save_vec_env_state(h5::require_group(file, "sampler/envs"), vec);
  file.close();
}

void load(const std::filesystem::path& path, VecEnv& vec) {
  const h5::File file = h5::File::open_read_only(path);
  load_vec_env_state(h5::open_group(file, "sampler/envs"), vec);
}

template <class Error, class Fn>
std::string error_of(Fn&& fn) {
  try {
    fn();
  } catch (const Error& error) {
    return error.what();
  }
  ADD_FAILURE() << "expected an exception";
  return "";
}

TEST(VecEnvState, ResumesBitForBitMidRunAcrossEpisodeResets) {
  const ScratchDir dir;
  VecEnv original = make_vec();
  Rng rng(11);
  const Counts before = run(original, rng, 40);
  EXPECT_GT(before.terminated + before.truncated, 0);  // episodes already restarted
  save(dir / "c.h5", original);

  // The restored VecEnv has lived longer than the original, through the very steps the
  // original is about to take: none of that may leak into the future (its cell stamps,
  // say, would count every UAV of those steps twice in the conflicts).
  VecEnv restored = make_vec();
  Rng same(11);
  run(restored, same, 100);
  load(dir / "c.h5", restored);
  for (int k = 0; k < kEnvs; ++k) {
    EXPECT_EQ(restored.episodes_started(k), original.episodes_started(k));
    EXPECT_EQ(restored.env(k).step_count(), original.env(k).step_count());
  }
  Counts after;
  expect_same_future(original, restored, rng, 300, after);
  EXPECT_GT(after.terminated, 2);  // successes and truncations both came through
  EXPECT_GT(after.truncated, 2);
}

TEST(VecEnvState, ResumesFromStepZero) {
  const ScratchDir dir;
  VecEnv original = make_vec();
  save(dir / "c.h5", original);
  VecEnv restored = make_vec(short_config(), kEnvs, kSeed);
  load(dir / "c.h5", restored);
  Rng rng(5);
  Counts counts;
  expect_same_future(original, restored, rng, 100, counts);
}

TEST(VecEnvState, ResumesRightAfterAnEpisodeEnded) {
  const ScratchDir dir;
  VecEnv original = make_vec();
  Rng rng(3);
  std::vector<int8_t> actions(original.agents());
  bool ended = false;
  for (int s = 0; s < 200 && !ended; ++s) {
    choose_actions(original, rng, actions);
    original.step(actions);
    for (int k = 0; k < kEnvs; ++k) ended |= original.terminated()[k] || original.truncated()[k];
  }
  ASSERT_TRUE(ended);
  save(dir / "c.h5", original);
  VecEnv restored = make_vec();
  load(dir / "c.h5", restored);
  Counts counts;
  expect_same_future(original, restored, rng, 100, counts);
}

TEST(VecEnvState, RestoredStateSavesToTheSameState) {
  const ScratchDir dir;
  VecEnv original = make_vec();
  Rng rng(8);
  run(original, rng, 17);
  save(dir / "a.h5", original);
  VecEnv restored = make_vec();
  load(dir / "a.h5", restored);
  for (int k = 0; k < kEnvs; ++k) {
    const EnvState a = original.env(k).export_state();
    const EnvState b = restored.env(k).export_state();
    EXPECT_EQ(a.rng, b.rng);
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.next_task_id, b.next_task_id);
    EXPECT_EQ(a.stamp, b.stamp);
    EXPECT_EQ(a.inventory, b.inventory);
    EXPECT_EQ(a.restock_open, b.restock_open);
    ASSERT_EQ(a.tasks.size(), b.tasks.size());
    for (size_t t = 0; t < a.tasks.size(); ++t) {
      EXPECT_EQ(a.tasks[t].id, b.tasks[t].id);
      EXPECT_EQ(a.tasks[t].holder, b.tasks[t].holder);
      EXPECT_EQ(a.tasks[t].late, b.tasks[t].late);
    }
    for (int i = 0; i < kFleet; ++i) {
      EXPECT_EQ(a.uavs[i].cell, b.uavs[i].cell);
      EXPECT_EQ(a.uavs[i].battery_wh, b.uavs[i].battery_wh);
      EXPECT_EQ(a.uavs[i].task_id, b.uavs[i].task_id);
    }
    EXPECT_EQ(metric_fields(a.metrics), metric_fields(b.metrics));
  }
}

TEST(VecEnvState, OtherEnvironmentCountOrFleetSizeIsAUsageErrorNamingBoth) {
  const ScratchDir dir;
  save(dir / "c.h5", make_vec());
  VecEnv fewer = make_vec(short_config(), 2);
  EXPECT_NE(error_of<UsageError>([&] {
              load(dir / "c.h5", fewer);
            }).find("checkpoint holds 3 environments of 4 UAVs; this run has 2 of 4"),
            std::string::npos);
  VecEnv smaller = make_vec(short_config(2));
  EXPECT_NE(error_of<UsageError>([&] {
              load(dir / "c.h5", smaller);
            }).find("checkpoint holds 3 environments of 4 UAVs; this run has 3 of 2"),
            std::string::npos);
}

TEST(VecEnvState, OtherConfigurationOrSeedIsAUsageErrorNamingTheKey) {
  const ScratchDir dir;
  save(dir / "c.h5", make_vec());
  EnvConfig c = short_config();
  c.max_active = 12;
  VecEnv other = make_vec(c);
  EXPECT_NE(error_of<UsageError>([&] {
              load(dir / "c.h5", other);
            }).find("tasks.max_active = 10 in the checkpoint, 12 in this run"),
            std::string::npos);
  VecEnv reseeded = make_vec(short_config(), kEnvs, kSeed + 1);
  EXPECT_NE(error_of<UsageError>([&] {
              load(dir / "c.h5", reseeded);
            }).find("seeded with 7; this run's with 8"),
            std::string::npos);
}

// Re-creates dataset NAME of the saved group with other contents.
template <class T>
void replace_dataset(const std::filesystem::path& path, const std::string& name,
                     const std::vector<T>& data, const std::vector<hsize_t>& dims) {
  h5::File file = h5::File::open_read_write(path);
  const std::string full = "sampler/envs/" + name;
  ASSERT_GE(H5Ldelete(file.id(), full.c_str(), H5P_DEFAULT), 0);
  if (!dims.empty() || !data.empty()) {
    h5::write_array<T>(file, full, std::span<const T>(data), dims);
  }
  file.close();
}

TEST(VecEnvState, DamagedGroupIsARunErrorAndLeavesTheVecEnvAlone) {
  const ScratchDir dir;
  VecEnv original = make_vec();
  Rng rng(4);
  run(original, rng, 10);
  save(dir / "c.h5", original);
  VecEnv target = make_vec();
  const std::vector<float> before(target.observations().begin(), target.observations().end());
  auto expect_untouched = [&] {
    EXPECT_TRUE(same_bits<float>(target.observations(), std::span<const float>(before)));
    EXPECT_EQ(target.env(0).step_count(), 0);
  };

  {  // a dataset missing
    h5::File file = h5::File::open_read_write(dir / "c.h5");
    ASSERT_GE(H5Ldelete(file.id(), "sampler/envs/known_counts", H5P_DEFAULT), 0);
    file.close();
    EXPECT_NE(error_of<RunError>([&] { load(dir / "c.h5", target); }).find("known_counts"),
              std::string::npos);
    expect_untouched();
  }
  save(dir / "c.h5", original);
  {  // a dataset of the wrong shape
    replace_dataset<double>(dir / "c.h5", "inventory", std::vector<double>(kEnvs * 2, 1.0),
                            {kEnvs, 2});
    EXPECT_NE(error_of<RunError>([&] {
                load(dir / "c.h5", target);
              }).find("dataset 'inventory' has shape [3, 2], expected [3, 6]"),
              std::string::npos);
    expect_untouched();
  }
  save(dir / "c.h5", original);
  {  // a UAV of the last environment off the grid: nothing is restored, not even env 0
    std::vector<int64_t> uavs =
        h5::read_array<int64_t>(h5::File::open_read_only(dir / "c.h5"), "sampler/envs/uavs_counts")
            .data;
    const size_t width = uavs.size() / (kEnvs * kFleet);
    uavs[(kEnvs - 1) * kFleet * width] = 1000;  // x of UAV 0 of environment 2
    replace_dataset<int64_t>(dir / "c.h5", "uavs_counts", uavs, {kEnvs, kFleet, width});
    const std::string message = error_of<RunError>([&] { load(dir / "c.h5", target); });
    EXPECT_NE(message.find("environment 2"), std::string::npos) << message;
    EXPECT_NE(message.find("uav 0 cell.x = 1000"), std::string::npos) << message;
    expect_untouched();
  }
  {  // a group that holds no environment state at all
    h5::File file = h5::File::create(dir / "empty.h5");
    h5::require_group(file, "sampler/envs");
    file.close();
    EXPECT_NE(error_of<RunError>([&] { load(dir / "empty.h5", target); }).find("format"),
              std::string::npos);
  }
}

TEST(VecEnvState, ARecordingEnvKeepsLoggingAfterAnImport) {
  const EnvConfig c = short_config();
  const auto scenario = Scenario::load(c);
  Env source(c, scenario);
  source.reset(42);
  std::vector<int8_t> actions(kFleet);
  std::vector<float> rewards(kFleet);
  for (int s = 0; s < 12 && !source.done(); ++s) {
    envtest::seek_policy(source, actions);
    source.step(actions, rewards);
  }
  ASSERT_FALSE(source.done());
  Env target(c, scenario);
  target.set_record_tasks(true);
  target.import_state(source.export_state());
  ASSERT_EQ(static_cast<int>(target.task_log().size()), source.export_state().next_task_id);
  while (!target.done()) {
    envtest::seek_policy(target, actions);
    target.step(actions, rewards);
    envtest::seek_policy(source, actions);
    source.step(actions, rewards);
  }
  EXPECT_EQ(metric_fields(target.metrics()), metric_fields(source.metrics()));
  for (size_t id = 0; id < target.task_log().size(); ++id) {
    EXPECT_EQ(target.task_log()[id].id, static_cast<int>(id));
  }
}

}  // namespace
}  // namespace uavmarl
