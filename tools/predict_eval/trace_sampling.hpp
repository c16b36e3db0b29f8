#pragma once

#include <cstdint>
#include <vector>

#include "domain/time.hpp"
#include "predict_eval/door_trace.hpp"

namespace roomwise::tools {

/// How the evaluation turns a recorded trace into the measurements a fleet would have made.
struct SamplingConfig {
    enum class Kind {
        kDense,  ///< one measurement every `every` (24/7)
        kRobot,  ///< weekdays 08:00-18:00 UTC only, passes a uniform pass_min..pass_max apart
    };
    Kind kind = Kind::kDense;
    std::chrono::minutes every{10};
    std::chrono::minutes pass_min{15};
    std::chrono::minutes pass_max{45};
    std::uint64_t seed = 1;
};

/// The measurements of `trace` in [begin, end) under `config`. Dense samples fall 59 s into
/// every `every`-th minute counted from `begin` (per-minute recordings such as the FreMEn files
/// stamp each minute's line at its 59th second). Robot passes start at a random offset in
/// [0, pass_max) after 08:00 of each weekday. Deterministic for a seed; `salt` (e.g. the door)
/// gives each door its own stream.
[[nodiscard]] std::vector<TraceRow> sample_trace(const DoorTrace& trace, domain::Timestamp begin,
                                                 domain::Timestamp end,
                                                 const SamplingConfig& config, std::uint64_t salt);

}  // namespace roomwise::tools
