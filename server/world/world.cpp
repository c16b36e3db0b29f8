#include "world/world.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "absl/strings/str_format.h"
#include "world/map_file.hpp"
#include "world/yaml_fields.hpp"

namespace roomwise::world {
namespace {

using detail::FieldPath;
using domain::Point2;

std::string show_point(Point2 p) { return absl::StrFormat("(%.3f, %.3f)", p.x_m, p.y_m); }

double distance_to_rect(Point2 p, const domain::Room& r) {
    const double dx = std::max({r.x_min_m - p.x_m, 0.0, p.x_m - r.x_max_m});
    const double dy = std::max({r.y_min_m - p.y_m, 0.0, p.y_m - r.y_max_m});
    return std::hypot(dx, dy);
}

const char* state_name(domain::CellState s) {
    switch (s) {
        case domain::CellState::kFree: return "free";
        case domain::CellState::kOccupied: return "occupied";
        case domain::CellState::kUnknown: return "unknown";
    }
    return "?";
}

absl::StatusOr<const YAML::Node> list_field(const YAML::Node& root, const FieldPath& at,
                                            const std::string& key, bool required) {
    const YAML::Node n = root[key];
    if (!n.IsDefined() || n.IsNull()) {
        if (required) {
            return absl::InvalidArgumentError(absl::StrCat(at.child(key).str(), ": missing (a list expected)"));
        }
        return YAML::Node(YAML::NodeType::Sequence);
    }
    if (!n.IsSequence()) {
        return absl::InvalidArgumentError(
            absl::StrCat(at.child(key).str(), ": expected a list, got ", detail::show(n)));
    }
    return n;
}

absl::StatusOr<domain::Room> parse_room(const YAML::Node& n, const FieldPath& at) {
    if (!n.IsMap()) return absl::InvalidArgumentError(absl::StrCat(at.str(), ": expected a map"));
    domain::Room r;
    ROOMWISE_ASSIGN_OR_RETURN(r.id, detail::get_int(n, at, "id"));
    ROOMWISE_ASSIGN_OR_RETURN(r.name, detail::get_string(n, at, "name"));
    ROOMWISE_ASSIGN_OR_RETURN(r.kind, detail::get_string(n, at, "kind"));
    ROOMWISE_ASSIGN_OR_RETURN(r.x_min_m, detail::get_double(n, at, "x_min"));
    ROOMWISE_ASSIGN_OR_RETURN(r.x_max_m, detail::get_double(n, at, "x_max"));
    ROOMWISE_ASSIGN_OR_RETURN(r.y_min_m, detail::get_double(n, at, "y_min"));
    ROOMWISE_ASSIGN_OR_RETURN(r.y_max_m, detail::get_double(n, at, "y_max"));
    if (!(r.x_min_m < r.x_max_m) || !(r.y_min_m < r.y_max_m)) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "%s (id %d): empty range x [%g, %g] y [%g, %g]; need x_min < x_max and y_min < y_max",
            at.str(), r.id, r.x_min_m, r.x_max_m, r.y_min_m, r.y_max_m));
    }
    return r;
}

absl::StatusOr<domain::Door> parse_door(const YAML::Node& n, const FieldPath& at) {
    if (!n.IsMap()) return absl::InvalidArgumentError(absl::StrCat(at.str(), ": expected a map"));
    domain::Door d;
    ROOMWISE_ASSIGN_OR_RETURN(d.id, detail::get_int(n, at, "id"));
    ROOMWISE_ASSIGN_OR_RETURN(d.name, detail::get_string(n, at, "name"));
    ROOMWISE_ASSIGN_OR_RETURN(d.position.x_m, detail::get_double(n, at, "x"));
    ROOMWISE_ASSIGN_OR_RETURN(d.position.y_m, detail::get_double(n, at, "y"));
    ROOMWISE_ASSIGN_OR_RETURN(d.room_id, detail::get_int(n, at, "room"));
    if (detail::has(n, "init_open_possibility")) {
        ROOMWISE_ASSIGN_OR_RETURN(d.init_open_possibility,
                                  detail::get_double(n, at, "init_open_possibility"));
        if (!(d.init_open_possibility >= 0.0 && d.init_open_possibility <= 1.0)) {
            return absl::InvalidArgumentError(absl::StrCat(
                at.child("init_open_possibility").str(), ": must be in [0, 1], got ",
                d.init_open_possibility));
        }
    }
    return d;
}

absl::StatusOr<domain::ChargingStation> parse_station(const YAML::Node& n, const FieldPath& at) {
    if (!n.IsMap()) return absl::InvalidArgumentError(absl::StrCat(at.str(), ": expected a map"));
    domain::ChargingStation s;
    ROOMWISE_ASSIGN_OR_RETURN(s.id, detail::get_int(n, at, "id"));
    ROOMWISE_ASSIGN_OR_RETURN(s.name, detail::get_string(n, at, "name"));
    ROOMWISE_ASSIGN_OR_RETURN(s.position.x_m, detail::get_double(n, at, "x"));
    ROOMWISE_ASSIGN_OR_RETURN(s.position.y_m, detail::get_double(n, at, "y"));
    return s;
}

absl::Status check_point_free(const domain::OccupancyGrid& grid, Point2 p, const FieldPath& at,
                              const std::string& what, int id) {
    const auto s = grid.state_at(p);
    if (!s) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "%s (id %d): %s position %s is outside the map [%g, %g] x [%g, %g]", at.str(), id,
            what, show_point(p), grid.origin().x_m, grid.max_corner().x_m, grid.origin().y_m,
            grid.max_corner().y_m));
    }
    if (*s != domain::CellState::kFree) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "%s (id %d): %s position %s is in an %s cell of the map", at.str(), id, what,
            show_point(p), state_name(*s)));
    }
    return absl::OkStatus();
}

}  // namespace

absl::Status World::validate_target(Point2 p) const {
    if (!domain::is_finite(p)) {
        return absl::InvalidArgumentError(
            absl::StrCat("target ", show_point(p), " is not a finite point"));
    }
    const auto s = grid.state_at(p);
    if (!s) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "target %s is outside the map [%g, %g] x [%g, %g]", show_point(p), grid.origin().x_m,
            grid.max_corner().x_m, grid.origin().y_m, grid.max_corner().y_m));
    }
    if (*s == domain::CellState::kOccupied) {
        return absl::InvalidArgumentError(
            absl::StrCat("target ", show_point(p), " is in an occupied cell"));
    }
    if (*s == domain::CellState::kUnknown) {
        return absl::InvalidArgumentError(
            absl::StrCat("target ", show_point(p), " is in an unknown (unmapped) cell"));
    }
    return absl::OkStatus();
}

absl::StatusOr<World> load_world(const std::filesystem::path& building_yaml) {
    const std::string file = building_yaml.string();
    ROOMWISE_ASSIGN_OR_RETURN(const YAML::Node root, detail::load_yaml_file(file));
    if (!root.IsMap()) {
        return absl::InvalidArgumentError(absl::StrCat(file, ": expected a map at the top level"));
    }
    const FieldPath at{file, ""};
    World w;
    if (detail::has(root, "name")) {
        ROOMWISE_ASSIGN_OR_RETURN(w.building.name, detail::get_string(root, at, "name"));
    }
    ROOMWISE_ASSIGN_OR_RETURN(const std::string map, detail::get_string(root, at, "map"));
    const std::filesystem::path map_path = std::filesystem::path(map).is_absolute()
                                               ? std::filesystem::path(map)
                                               : building_yaml.parent_path() / map;
    ROOMWISE_ASSIGN_OR_RETURN(w.grid, load_occupancy_grid(map_path));

    if (detail::has(root, "robot")) {
        const YAML::Node robot = root["robot"];
        const FieldPath rat = at.child("robot");
        if (!robot.IsMap()) {
            return absl::InvalidArgumentError(absl::StrCat(rat.str(), ": expected a map"));
        }
        if (detail::has(robot, "radius_m")) {
            ROOMWISE_ASSIGN_OR_RETURN(const double r, detail::get_double(robot, rat, "radius_m"));
            if (!(r > 0.0 && r < 5.0)) {
                return absl::InvalidArgumentError(absl::StrCat(
                    rat.child("radius_m").str(), ": must be in (0, 5) metres, got ", r));
            }
            w.robot.radius_m = r;
        }
    }

    ROOMWISE_ASSIGN_OR_RETURN(const YAML::Node rooms, list_field(root, at, "rooms", true));
    ROOMWISE_ASSIGN_OR_RETURN(const YAML::Node doors, list_field(root, at, "doors", true));
    ROOMWISE_ASSIGN_OR_RETURN(const YAML::Node stations,
                              list_field(root, at, "charging_stations", false));

    const Point2 lo = w.grid.origin();
    const Point2 hi = w.grid.max_corner();
    std::set<int> ids;
    for (std::size_t i = 0; i < rooms.size(); ++i) {
        const FieldPath rat = at.child("rooms").index(i);
        ROOMWISE_ASSIGN_OR_RETURN(domain::Room r, parse_room(rooms[i], rat));
        if (!ids.insert(r.id).second) {
            return absl::InvalidArgumentError(
                absl::StrCat(rat.child("id").str(), ": duplicate room id ", r.id));
        }
        if (r.x_min_m < lo.x_m || r.y_min_m < lo.y_m || r.x_max_m > hi.x_m || r.y_max_m > hi.y_m) {
            return absl::InvalidArgumentError(absl::StrFormat(
                "%s (id %d): range x [%g, %g] y [%g, %g] is not inside the map [%g, %g] x [%g, %g]",
                rat.str(), r.id, r.x_min_m, r.x_max_m, r.y_min_m, r.y_max_m, lo.x_m, hi.x_m,
                lo.y_m, hi.y_m));
        }
        for (const auto& o : w.building.rooms) {
            // Rooms may share an edge (limits are inclusive) but not an area.
            const double ox = std::min(r.x_max_m, o.x_max_m) - std::max(r.x_min_m, o.x_min_m);
            const double oy = std::min(r.y_max_m, o.y_max_m) - std::max(r.y_min_m, o.y_min_m);
            if (ox > 1e-9 && oy > 1e-9) {
                return absl::InvalidArgumentError(absl::StrFormat(
                    "%s (id %d '%s'): overlaps room %d '%s' by %.2f x %.2f m", rat.str(), r.id,
                    r.name, o.id, o.name, ox, oy));
            }
        }
        w.building.rooms.push_back(std::move(r));
    }

    ids.clear();
    for (std::size_t i = 0; i < doors.size(); ++i) {
        const FieldPath dat = at.child("doors").index(i);
        ROOMWISE_ASSIGN_OR_RETURN(domain::Door d, parse_door(doors[i], dat));
        if (!ids.insert(d.id).second) {
            return absl::InvalidArgumentError(
                absl::StrCat(dat.child("id").str(), ": duplicate door id ", d.id));
        }
        const domain::Room* room = w.room(d.room_id);
        if (room == nullptr) {
            return absl::InvalidArgumentError(absl::StrFormat(
                "%s (id %d): room %d does not exist", dat.child("room").str(), d.id, d.room_id));
        }
        if (const auto inside = w.building.room_at(d.position)) {
            return absl::InvalidArgumentError(absl::StrFormat(
                "%s (id %d): position %s is inside room %d; a door's sensing point must be "
                "outside its room, on the corridor side", dat.str(), d.id, show_point(d.position),
                *inside));
        }
        const double dist = distance_to_rect(d.position, *room);
        if (dist > kMaxDoorDistanceM) {
            return absl::InvalidArgumentError(absl::StrFormat(
                "%s (id %d): position %s is %.2f m from room %d '%s'; must be within %.1f m",
                dat.str(), d.id, show_point(d.position), dist, room->id, room->name,
                kMaxDoorDistanceM));
        }
        if (auto s = check_point_free(w.grid, d.position, dat, "door", d.id); !s.ok()) return s;
        w.building.doors.push_back(std::move(d));
    }

    ids.clear();
    for (std::size_t i = 0; i < stations.size(); ++i) {
        const FieldPath sat = at.child("charging_stations").index(i);
        ROOMWISE_ASSIGN_OR_RETURN(domain::ChargingStation s, parse_station(stations[i], sat));
        if (!ids.insert(s.id).second) {
            return absl::InvalidArgumentError(
                absl::StrCat(sat.child("id").str(), ": duplicate station id ", s.id));
        }
        if (auto st = check_point_free(w.grid, s.position, sat, "station", s.id); !st.ok()) {
            return st;
        }
        w.building.stations.push_back(std::move(s));
    }
    return w;
}

}  // namespace roomwise::world
