#pragma once

#include <cstdint>
#include <string>

namespace roomwise::app {

/// Prometheus text exposition of the server's counters.
class Metrics {
public:
    [[nodiscard]] std::string render(std::size_t connected_robots,
                                     std::uint64_t measurements_ingested) const;
};

}  // namespace roomwise::app
