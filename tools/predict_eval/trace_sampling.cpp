#include "predict_eval/trace_sampling.hpp"

#include <random>

namespace roomwise::tools {

std::vector<TraceRow> sample_trace(const DoorTrace& trace, domain::Timestamp begin,
                                   domain::Timestamp end, const SamplingConfig& config,
                                   std::uint64_t salt) {
    using namespace std::chrono;
    std::vector<TraceRow> out;
    auto take = [&](domain::Timestamp t) {
        if (auto s = trace.state_at(t)) out.push_back({t, *s});
    };
    if (config.kind == SamplingConfig::Kind::kDense) {
        for (auto t = begin + seconds(59); t < end; t += config.every) take(t);
        return out;
    }
    std::mt19937_64 rng(config.seed * 0x9E3779B97F4A7C15ULL + salt);
    std::uniform_int_distribution<long> pass_s(duration_cast<seconds>(config.pass_min).count(),
                                               duration_cast<seconds>(config.pass_max).count());
    std::uniform_int_distribution<long> first_s(
        0, duration_cast<seconds>(config.pass_max).count() - 1);
    for (auto day = floor<days>(begin); day < end; day += days(1)) {
        const weekday wd{sys_days{day}};
        if (wd.iso_encoding() > 5) continue;
        const auto from = std::max<domain::Timestamp>(begin, day + hours(8));
        const auto to = std::min<domain::Timestamp>(end, day + hours(18));
        for (auto t = day + hours(8) + seconds(first_s(rng)); t < to; t += seconds(pass_s(rng))) {
            if (t >= from) take(t);
        }
    }
    return out;
}

}  // namespace roomwise::tools
