#include "app/metrics.hpp"

#include "absl/strings/str_cat.h"

namespace roomwise::app {

std::string Metrics::render(std::size_t connected_robots,
                            std::uint64_t measurements_ingested) const {
    return absl::StrCat(
        "# HELP roomwise_connected_robots Robots with an open stream.\n"
        "# TYPE roomwise_connected_robots gauge\n"
        "roomwise_connected_robots ", connected_robots, "\n",
        "# HELP roomwise_measurements_ingested_total Door measurements stored since start.\n"
        "# TYPE roomwise_measurements_ingested_total counter\n"
        "roomwise_measurements_ingested_total ", measurements_ingested, "\n");
}

}  // namespace roomwise::app
