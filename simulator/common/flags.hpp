#pragma once

#include <memory>
#include <optional>
#include <string>

#include "absl/status/status.h"

namespace roomwise::common {

/// Command-line flags with environment fallback, for the app layer of agent, simulator, bridge,
/// vehicle and tools: CLI11 (libcli11-dev) parses, this adds Roomwise's naming convention.
/// Flag `--sensor-range` reads `ROOMWISE_SENSOR_RANGE` when not given; flags win over the
/// environment, the environment over the defaults already in the targets. Unknown flags and
/// stray arguments are an error.
class FlagParser {
public:
    /// Whether a flag not given on the command line falls back to its ROOMWISE_* variable
    /// (the tools, run beside agents and simulators, take flags only).
    enum class Environment { kRead, kIgnore };

    explicit FlagParser(std::string program, Environment environment = Environment::kRead);
    ~FlagParser();
    FlagParser(const FlagParser&) = delete;
    FlagParser& operator=(const FlagParser&) = delete;

    void add(const std::string& name, std::string* target, const std::string& help);
    void add(const std::string& name, double* target, const std::string& help);
    void add(const std::string& name, int* target, const std::string& help);
    void add(const std::string& name, long* target, const std::string& help);
    /// Unset unless given.
    void add(const std::string& name, std::optional<double>* target, const std::string& help);
    /// `--name` alone sets true; `--name=false` and ROOMWISE_NAME=false set false.
    void add(const std::string& name, bool* target, const std::string& help);

    /// Parse the environment and `--name value` / `--name=value` arguments. `--help` sets
    /// help_requested(). Errors name the flag and the bad value.
    [[nodiscard]] absl::Status parse(int argc, const char* const* argv);
    [[nodiscard]] bool help_requested() const { return help_; }
    [[nodiscard]] std::string usage() const;
    /// Whether `name` (without "--") was added.
    [[nodiscard]] bool has(const std::string& name) const;
    /// The environment variable of flag `name`.
    [[nodiscard]] static std::string env_name(const std::string& name);

private:
    struct Impl;  // CLI11 is header-only and heavy: kept out of every includer
    std::unique_ptr<Impl> impl_;
    Environment environment_;
    bool help_ = false;
};

}  // namespace roomwise::common
