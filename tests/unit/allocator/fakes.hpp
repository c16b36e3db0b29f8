#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "domain/building.hpp"
#include "domain/fleet_state.hpp"
#include "domain/open_possibility.hpp"
#include "domain/task.hpp"
#include "domain/time.hpp"
#include "domain/travel_cost_estimator.hpp"
#include "domain/weights.hpp"

namespace roomwise::allocator::testing {

using namespace std::chrono_literals;
using domain::Point2;
using domain::Timestamp;

/// Monday 2026-06-01 10:00:00 UTC.
inline Timestamp monday_10am() {
    using namespace std::chrono;
    return sys_days{year{2026} / June / 1} + 10h;
}

/// Euclidean distance, 1 m/s, `pct_per_m` battery per metre; points in `unreachable` cannot
/// be reached (nor left). Counts its calls.
class FakeEstimator final : public domain::TravelCostEstimator {
public:
    double pct_per_m = 0.1;
    double speed_mps = 1.0;
    std::vector<Point2> unreachable;
    mutable int batch_calls = 0;
    mutable int single_calls = 0;

    std::vector<std::optional<domain::TravelCost>> estimate_many(
        Point2 from, std::span<const Point2> targets) const override {
        ++batch_calls;
        std::vector<std::optional<domain::TravelCost>> out;
        out.reserve(targets.size());
        for (const auto& t : targets) out.push_back(cost(from, t));
        return out;
    }
    std::optional<domain::TravelCost> estimate(Point2 from, Point2 to) const override {
        ++single_calls;
        return cost(from, to);
    }
    /// Coarse costs: exact ones plus `coarse_extra_m` metres of detour to the listed targets
    /// (never cheaper, as the interface requires).
    std::vector<std::pair<Point2, double>> coarse_extra_m;
    mutable int coarse_calls = 0;
    std::vector<std::optional<domain::TravelCost>> estimate_many_coarse(
        Point2 from, std::span<const Point2> targets) const override {
        ++coarse_calls;
        std::vector<std::optional<domain::TravelCost>> out;
        out.reserve(targets.size());
        for (const auto& t : targets) {
            auto c = cost(from, t);
            for (const auto& [p, extra] : coarse_extra_m) {
                if (c && p == t) {
                    c->length_m += extra;
                    c->battery_pct += extra * pct_per_m;
                    c->duration_s += extra / speed_mps;
                }
            }
            out.push_back(c);
        }
        return out;
    }

private:
    bool blocked(Point2 p) const {
        for (const auto& u : unreachable) {
            if (u == p) return true;
        }
        return false;
    }
    std::optional<domain::TravelCost> cost(Point2 from, Point2 to) const {
        if (blocked(from) || blocked(to)) return std::nullopt;
        const double d = domain::distance_m(from, to);
        return domain::TravelCost{d, 0.0, d * pct_per_m, d / speed_mps};
    }
};

/// A lookup given by a function; records the times it was asked about.
class FakeLookup final : public domain::OpenPossibilityLookup {
public:
    std::function<double(domain::DoorId, Timestamp)> fn = [](domain::DoorId, Timestamp) {
        return 0.5;
    };
    mutable std::vector<std::pair<domain::DoorId, Timestamp>> asked;
    double possibility(domain::DoorId door, Timestamp at) const override {
        asked.emplace_back(door, at);
        return fn(door, at);
    }
};

/// Corridor along y = 0; three rooms north of it, each with a door on the corridor side.
/// Room r (1..3) spans x in [10(r-1), 10(r-1)+4], y in [2, 6]; door r at (10(r-1)+2, 1.5).
inline domain::Building test_building() {
    domain::Building b;
    b.name = "test";
    for (int r = 1; r <= 3; ++r) {
        const double x0 = 10.0 * (r - 1);
        b.rooms.push_back(domain::Room{r, "room", "office", x0, x0 + 4.0, 2.0, 6.0});
        b.doors.push_back(domain::Door{r, "door", Point2{x0 + 2.0, 1.5}, r, 0.5});
    }
    b.stations.push_back(domain::ChargingStation{1, "s1", Point2{0.0, 0.0}});
    b.stations.push_back(domain::ChargingStation{2, "s2", Point2{30.0, 0.0}});
    return b;
}

inline domain::Task execute_task(domain::TaskId id, Point2 target, Timestamp created,
                                 int priority = 2,
                                 std::optional<domain::TaskId> dependency = std::nullopt) {
    domain::Task t;
    t.id = id;
    t.type = domain::TaskType::kExecute;
    t.status = domain::TaskStatus::kPending;
    t.priority = priority;
    t.target_id = 100 + id;
    t.target = target;
    t.dependency = dependency;
    t.created_at = created;
    return t;
}

inline domain::StationState station(const domain::Building& b, int i,
                                    domain::StationStatus status = domain::StationStatus::kFree,
                                    double remaining_s = 0.0) {
    domain::StationState s;
    s.station = b.stations.at(static_cast<std::size_t>(i));
    s.status = status;
    s.remaining = domain::Seconds(remaining_s);
    if (status != domain::StationStatus::kFree) s.robot_id = "other";
    return s;
}

inline domain::DoorState door_state(const domain::Building& b, int i,
                                    std::optional<Timestamp> last_update = std::nullopt,
                                    bool is_used = false) {
    domain::DoorState d;
    d.door = b.doors.at(static_cast<std::size_t>(i));
    d.last_update = last_update;
    if (last_update) d.open = true;
    d.is_used = is_used;
    return d;
}

/// A model where only the terms a test sets count.
inline domain::CostModel zero_model() {
    domain::CostModel m;
    m.execute = domain::ExecuteWeights{0.0, 0.0, 0.0, 0.0, 1e9};
    m.door = domain::DoorWeights{0.0, 0.0, 0.0, 0.0};
    m.station = domain::StationWeights{0.0, 0.0};
    m.thresholds.reserve_battery_pct = 0.0;
    return m;
}

inline domain::TaskRequest request_at(Point2 p, double battery_pct = 80.0) {
    return domain::TaskRequest{"r1", battery_pct, domain::Pose2{p.x_m, p.y_m, 0.0}};
}

}  // namespace roomwise::allocator::testing
