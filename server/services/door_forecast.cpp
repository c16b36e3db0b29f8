#include "services/door_forecast.hpp"

#include "allocator/door_outlook.hpp"

namespace roomwise::services {
namespace {

using namespace std::chrono_literals;

constexpr domain::Duration kHalfHour = 30min;

}  // namespace

std::vector<domain::Timestamp> weekday_hours(domain::Timestamp now, int iso_weekday) {
    using namespace std::chrono;
    const auto today = floor<days>(now);
    const int today_wd = domain::week_time_of(now).iso_weekday;
    const auto day = today + days((iso_weekday - today_wd + 7) % 7);
    std::vector<domain::Timestamp> out;
    out.reserve(24);
    for (int h = 0; h < 24; ++h) {
        domain::Timestamp start = day + hours(h);
        // Only today's hours can have their middle behind now: those move to next week.
        if (start + kHalfHour < now) start += days(7);
        out.push_back(start);
    }
    return out;
}

std::vector<domain::Timestamp> consecutive_hours(domain::Timestamp first, int count) {
    const auto start = std::chrono::floor<std::chrono::hours>(first);
    std::vector<domain::Timestamp> out;
    out.reserve(static_cast<std::size_t>(count > 0 ? count : 0));
    for (int h = 0; h < count; ++h) out.push_back(start + std::chrono::hours(h));
    return out;
}

std::vector<DoorForecast> forecast_doors(domain::Timestamp now, const DoorPredictionSource& source,
                                         std::span<const domain::DoorState> doors,
                                         std::span<const domain::Timestamp> hour_starts,
                                         const NextOpenRule& rule) {
    const auto& lookup = source.lookup();
    allocator::OutlookConfig oc;
    oc.horizon_s = domain::Seconds(rule.horizon).count();
    oc.step_s = domain::Seconds(rule.step).count();
    oc.good_p = rule.threshold;
    oc.observation_hold_s = rule.observation_hold_s;
    // The allocator's view of the doors over the horizon: the same samples, the same hold.
    const allocator::DoorOutlook outlook(now, lookup, doors, oc, /*informed=*/true);
    std::vector<DoorForecast> out;
    out.reserve(doors.size());
    for (const auto& d : doors) {
        DoorForecast f;
        f.door = d.door.id;
        f.hours.reserve(hour_starts.size());
        for (const auto start : hour_starts) {
            const auto at = start + kHalfHour;
            f.hours.push_back(HourForecast{start, at, lookup.possibility(d.door.id, at),
                                           source.uncertainty(d.door.id, at)});
        }
        // next_at_least looks at samples up to a step past the horizon; the horizon is a promise.
        if (auto next = outlook.next_at_least(d.door.id, now, rule.threshold);
            next && *next <= now + rule.horizon) {
            // The outlook's sample times are computed in double seconds since the epoch, which
            // leaves them up to a microsecond off the step (09:04:59.9999998 shows as 09:04);
            // a later sample is put back on its whole second.
            f.next_likely_open =
                *next == now ? now : std::chrono::round<std::chrono::seconds>(*next);
        }
        f.description = source.describe(d.door.id);
        out.push_back(std::move(f));
    }
    return out;
}

}  // namespace roomwise::services
