#include "allocator/charging_kind.hpp"

#include <algorithm>
#include <vector>

#include "absl/strings/str_format.h"
#include "allocator/allocator.hpp"
#include "allocator/cost_functions.hpp"
#include "allocator/ranking.hpp"

namespace roomwise::allocator {

bool ChargingKind::offer(const DecisionContext& ctx,
                         std::span<const std::optional<domain::TravelCost>> /*legs*/,
                         const std::string& why_not_before, Decision& d, std::string& why_not) {
    const auto& stations = ctx.snapshot.stations;
    ++d.stats.estimator_batch_calls;
    const auto costs = ctx.estimator.estimate_many(ctx.here, ctx.stations);
    std::vector<Scored> scored;
    scored.reserve(stations.size());
    for (std::size_t i = 0; i < stations.size(); ++i) {
        const auto& s = stations[i];
        if (ctx.options.excluded_stations.contains(s.station.id)) {
            ++d.stats.excluded;
            continue;
        }
        if (!costs[i]) {
            ++d.stats.unreachable;
            continue;
        }
        CostInputs in;
        in.battery_pct = costs[i]->battery_pct;
        in.goals = 1;
        in.travel_s = costs[i]->duration_s;
        // T_remain is 0 for a free station and for one already held by this robot.
        const bool ours = s.robot_id && *s.robot_id == ctx.request.robot_id;
        in.remaining_s = (s.status == domain::StationStatus::kFree || ours)
                             ? 0.0
                             : std::max(0.0, s.remaining.count());
        in.reserve_after_pct = ctx.battery_pct - in.battery_pct;
        Scored sc{i, 0.0, s.station.id, station_cost(in, ctx.model.station), in};
        sc.cost = sc.terms.sum();
        scored.push_back(sc);
        ++d.candidates_considered;
    }
    if (scored.empty()) {
        why_not = absl::StrFormat(
            "%s, but no charging station is reachable (%d stations, %d excluded)", why_not_before,
            stations.size(), d.stats.excluded);
        return false;
    }
    rank(scored);
    const std::size_t keep = std::min(scored.size(), ctx.wanted);
    for (std::size_t k = 0; k < keep; ++k) {
        const auto& sc = scored[k];
        const auto& s = stations[sc.index];
        Offer o;
        o.type = domain::TaskType::kCharging;
        o.goals.push_back(Goal{s.station.id, std::nullopt, s.station.position,
                               after(ctx.now, sc.inputs.travel_s)});
        o.cost = sc.cost;
        o.terms = sc.terms;
        o.inputs = sc.inputs;
        add_offer(d, std::move(o));
    }
    d.reason = absl::StrFormat(
        "%s: station %d, cost %.3f (battery %.3f + time %.3f), %d candidates", why_not_before,
        d.offer->goals.front().target_id, d.offer->cost, d.offer->terms.battery,
        d.offer->terms.time, d.candidates_considered);
    return true;
}

}  // namespace roomwise::allocator
