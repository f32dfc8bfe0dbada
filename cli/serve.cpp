// `uavmarl serve`: the operations page and its JSON API over one live simulation driven
// by a policy (--policy NAME or --checkpoint FILE), or the replay of an evaluation's
// recorded episodes (--replay FILE.h5). Runs until SIGINT or SIGTERM (exit 130).
#include <cstdio>
#include <cstdlib>

#include "cli/commands.h"
#include "cli/options.h"
#include "cli/registry_setup.h"
#include "core/config/run_keys.h"
#include "core/env/env_keys.h"
#include "core/error.h"
#include "core/exec/interrupt.h"
#include "core/serve/live_session.h"
#include "core/serve/replay_session.h"
#include "core/serve/serve_keys.h"
#include "core/serve/serve_policy.h"
#include "core/serve/serve_runner.h"
#include "core/serve/serve_token.h"

namespace uavmarl::cli {
namespace {

const CommandOptions kServeOptions{
    .switches = {},
    .values = {
        {"checkpoint", "FILE", "drive the live simulation with the policy trained into FILE"},
        {"replay", "FILE", "replay the episodes recorded in FILE (uavmarl eval --record K)"},
        {"token", "TOKEN",
         "require 'Authorization: Bearer TOKEN' on every POST (seen by every user of this "
         "machine in the process list: prefer --token-file or UAVMARL_SERVE_TOKEN)"},
        {"token-file", "FILE", "as --token, with the token read from FILE (one line)"}}};

// The token of --token, --token-file or UAVMARL_SERVE_TOKEN, and the warning when the
// server can be reached from elsewhere and driven without one.
std::string token_for(const ParsedCommandLine& parsed, const ServeSettings& settings) {
  TokenSources sources;
  sources.option = parsed.value("token");
  sources.file = parsed.value("token-file");
  if (const char* variable = std::getenv(kServeTokenVariable)) sources.environment = variable;
  std::string token = serve_token(sources);
  if (const auto warning = exposure_warning(settings.address, !token.empty())) {
    std::fprintf(stderr, "%s\n", warning->c_str());
  }
  return token;
}

// A replay plays the file's own configuration: an environment key given anyway would be
// silently ignored, so it is refused instead.
void refuse_env_keys_for_replay(const config::Config& config) {
  config::Schema env_keys;
  declare_env_keys(env_keys);
  for (const std::string& key : env_keys.key_names()) {
    if (!config.is_default(key)) {
      throw UsageError("--replay uses the configuration stored in its file; " + key +
                       " was given (" + config.origin(key) + ")");
    }
  }
}

}  // namespace

int run_serve(const Args& args) {
  // From the start: a signal while a checkpoint loads or a replay is checked still ends
  // with 130, once that is done, instead of killing the process.
  InterruptWatch interrupt;
  Registry& registry = registry_for(args);
  config::Schema schema = run_schema(registry);
  declare_serve_keys(schema);
  const ParsedCommandLine parsed = parse_command_line(schema, "serve", args, kServeOptions);
  if (parsed.help) {
    std::fputs(help_text(schema, "serve", {}, kServeOptions).c_str(), stdout);
    return kExitOk;
  }
  const ServeSettings settings = serve_settings_from(parsed.config);
  const std::string token = token_for(parsed, settings);
  const std::string replay = parsed.value("replay").value_or("");
  const std::string checkpoint = parsed.value("checkpoint").value_or("");
  if (!replay.empty() && (!checkpoint.empty() || !parsed.config.is_default("eval.policy"))) {
    throw UsageError("--replay plays recorded actions: it takes no --checkpoint or --policy");
  }
  std::unique_ptr<ServeSession> session;
  std::string what;
  if (!replay.empty()) {
    refuse_env_keys_for_replay(parsed.config);
    auto replaying = std::make_unique<ReplaySession>(replay, schema, settings);
    what = "replay of " + std::to_string(replaying->episodes().size()) + " episodes of " + replay;
    session = std::move(replaying);
  } else {
    const EnvConfig env = env_config_from(parsed.config);
    const auto scenario = Scenario::load(env);
    const ServePolicy policy = serve_policy(registry, parsed.config, env, scenario, checkpoint);
    session = std::make_unique<LiveSession>(env, scenario, policy.make, settings,
                                            config::eval_settings_from(parsed.config).stochastic);
    what = "live simulation, " + policy.name + ", N = " + std::to_string(env.fleet_size) +
           " UAVs, " + scenario->origin();
  }
  ServeRun run;
  run.session = session.get();
  run.settings = settings;
  run.token = token;
  run.stop = interrupt.flag();
  run.on_listening = [&](const std::string& address, int port) {
    const bool v6 = address.find(':') != std::string::npos;
    std::printf("serving %s at http://%s%s%s:%d/\n", what.c_str(), v6 ? "[" : "", address.c_str(),
                v6 ? "]" : "", port);
    std::fflush(stdout);
  };
  const std::uint64_t ticks = run_serve(run);
  std::fprintf(stderr, "uavmarl: interrupted after %llu clock ticks; stopped serving\n",
               static_cast<unsigned long long>(ticks));
  return kExitInterrupted;
}

}  // namespace uavmarl::cli
