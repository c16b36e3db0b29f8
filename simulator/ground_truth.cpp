#include "simulator/ground_truth.hpp"

namespace roomwise::sim {

std::vector<TruthRow> ground_truth(const DoorSchedule& schedule, const domain::Building& building) {
    std::vector<TruthRow> rows;
    for (const auto& d : building.doors) {
        const auto* room = building.room(d.room_id);
        const std::string kind = room != nullptr ? room->kind : "";
        const auto& profile = schedule.profile_for(d.id, kind);
        for (int wd = 1; wd <= 7; ++wd) {
            for (int h = 0; h < 24; ++h) {
                rows.push_back({d.id, d.room_id, kind, wd, h, profile.at({wd, h})});
            }
        }
    }
    return rows;
}

}  // namespace roomwise::sim
