// The subcommands of `uavmarl`, one file each; main.cpp dispatches to them and maps
// errors to exit codes once.
#pragma once

#include <string>
#include <vector>

namespace uavmarl::cli {

using Args = std::vector<std::string>;

int run_train(const Args& args);
int run_eval(const Args& args);
int run_sweep(const Args& args);
int run_list(const Args& args);
int run_scenario(const Args& args);
int run_bench(const Args& args);
int run_serve(const Args& args);

// The entry point behind main(): dispatch, help, and the error-to-exit-code mapping.
int main_entry(int argc, char** argv);

}  // namespace uavmarl::cli
