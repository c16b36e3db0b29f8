#include "whatif/building_view.hpp"

#include "domain/truth_slot.hpp"

namespace roomwise::whatif {

common::Building building_view(const world::World& world) {
    const auto& g = world.grid;
    std::vector<int8_t> values;
    values.reserve(static_cast<std::size_t>(g.width()) * static_cast<std::size_t>(g.height()));
    // Image order: row 0 is the top (max y).
    for (int y = g.height() - 1; y >= 0; --y) {
        for (int x = 0; x < g.width(); ++x) {
            switch (g.at({x, y})) {
                case world::CellState::kFree: values.push_back(0); break;
                case world::CellState::kOccupied: values.push_back(100); break;
                case world::CellState::kUnknown: values.push_back(-1); break;
            }
        }
    }
    common::Building b{world.building.name,
                       common::OccupancyGrid(g.origin().x_m, g.origin().y_m, g.resolution_m(),
                                             g.width(), g.height(), std::move(values)),
                       {},
                       {},
                       {}};
    for (const auto& r : world.building.rooms) {
        b.rooms.push_back({r.id, r.name, r.kind, r.x_min_m, r.x_max_m, r.y_min_m, r.y_max_m});
    }
    for (const auto& d : world.building.doors) {
        b.doors.push_back({d.id, d.name, {d.position.x_m, d.position.y_m}, d.room_id});
    }
    for (const auto& s : world.building.stations) {
        b.stations.push_back({s.id, s.name, {s.position.x_m, s.position.y_m}});
    }
    return b;
}

std::vector<domain::OpenPossibility> oracle_rows(const std::vector<sim::TruthRow>& truth) {
    std::vector<domain::OpenPossibility> out;
    out.reserve(truth.size());
    for (const auto& r : truth) {
        out.push_back(domain::truth_slot(r.door_id, r.iso_weekday, r.hour, r.open_probability));
    }
    return out;
}

}  // namespace roomwise::whatif
