#pragma once
// The atb subcommands. Each returns the process exit code: 0 success, 1 simulation failed,
// 2 bad input or usage (thrown as UsageError or InputError and reported by main).

#include <string>
#include <vector>

namespace atb::app {

int runCommand(const std::vector<std::string>& args);
int muscleEvalCommand(const std::vector<std::string>& args);
int curvesCommand(const std::vector<std::string>& args);
int benchCommand(const std::vector<std::string>& args);

}  // namespace atb::app
