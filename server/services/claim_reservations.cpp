#include "services/claim_reservations.hpp"

namespace roomwise::services {
namespace {

using Entry = ClaimReservations::Entry;
using Time = ClaimReservations::Time;

template <class Map, class Set>
void exclude_live(Map& entries, Set& excluded, Time snapshot_loaded, Time now,
                  std::chrono::milliseconds hold) {
    for (auto it = entries.begin(); it != entries.end();) {
        const Entry& e = it->second;
        if (now - e.settled.value_or(e.reserved) >= hold) {
            it = entries.erase(it);
            continue;
        }
        if (!e.settled || *e.settled >= snapshot_loaded) excluded.insert(it->first);
        ++it;
    }
}

}  // namespace

template <class F>
void ClaimReservations::for_each_key(const allocator::Offer& offer, F&& f) {
    switch (offer.type) {
        case domain::TaskType::kExecute:
            for (auto id : offer.task_ids) f(tasks_, id);
            break;
        case domain::TaskType::kGatherEnvironmentInfo:
            if (!offer.goals.empty()) {
                f(doors_, static_cast<domain::DoorId>(offer.goals.front().target_id));
            }
            break;
        case domain::TaskType::kCharging:
            if (!offer.goals.empty()) {
                f(stations_, static_cast<domain::StationId>(offer.goals.front().target_id));
            }
            break;
    }
}

void ClaimReservations::exclude_reserved(allocator::AllocateOptions& options, Time snapshot_loaded,
                                         Time now) {
    exclude_live(tasks_, options.excluded_tasks, snapshot_loaded, now, hold_);
    exclude_live(doors_, options.excluded_doors, snapshot_loaded, now, hold_);
    exclude_live(stations_, options.excluded_stations, snapshot_loaded, now, hold_);
}

bool ClaimReservations::conflicts(const allocator::Offer& offer, Time snapshot_loaded, Time now) {
    bool hit = false;
    for_each_key(offer, [&](auto& map, auto id) {
        const auto it = map.find(id);
        if (it == map.end()) return;
        const Entry& e = it->second;
        if (now - e.settled.value_or(e.reserved) >= hold_) return;
        if (!e.settled || *e.settled >= snapshot_loaded) hit = true;
    });
    return hit;
}

void ClaimReservations::reserve(const allocator::Offer& offer, Time now) {
    for_each_key(offer, [now](auto& map, auto id) { map[id] = Entry{now, std::nullopt}; });
}

void ClaimReservations::settle(const allocator::Offer& offer, Time now) {
    for_each_key(offer, [now](auto& map, auto id) {
        auto& e = map[id];
        if (e.reserved == Time{}) e.reserved = now;
        e.settled = now;
    });
}

void ClaimReservations::release(const allocator::Offer& offer) {
    for_each_key(offer, [](auto& map, auto id) { map.erase(id); });
}

}  // namespace roomwise::services
