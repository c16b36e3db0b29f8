#pragma once

#include <functional>
#include <string>
#include <vector>

#include "absl/status/status.h"

namespace roomwise::common {

/// Command-line flags with environment fallback, for the app layer of agent and simulator.
/// Flag `--sensor-range` reads `ROOMWISE_SENSOR_RANGE` when not given; flags win over the
/// environment, the environment over the defaults already in the targets.
class FlagParser {
public:
    explicit FlagParser(std::string program) : program_(std::move(program)) {}

    void add(const std::string& name, std::string* target, const std::string& help);
    void add(const std::string& name, double* target, const std::string& help);
    void add(const std::string& name, int* target, const std::string& help);
    void add(const std::string& name, bool* target, const std::string& help);

    /// Parse the environment, then `--name value` / `--name=value` arguments. `--help` sets
    /// help_requested(). Errors name the flag and the bad value.
    [[nodiscard]] absl::Status parse(int argc, char** argv);
    [[nodiscard]] bool help_requested() const { return help_; }
    [[nodiscard]] std::string usage() const;
    /// The environment variable of flag `name`.
    [[nodiscard]] static std::string env_name(const std::string& name);

private:
    struct Flag {
        std::string name;
        std::string help;
        std::string default_text;
        bool is_bool = false;
        std::function<absl::Status(const std::string&)> set;
    };
    std::string program_;
    std::vector<Flag> flags_;
    bool help_ = false;
};

}  // namespace roomwise::common
