#pragma once

// Fakes of the service ports and of FleetEvents, shared by the services' unit tests.

#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "domain/building.hpp"
#include "domain/clock.hpp"
#include "domain/geometry.hpp"
#include "memory/memory_task_store.hpp"
#include "services/fleet_events.hpp"
#include "services/ports/environment_store.hpp"
#include "services/ports/path_planner.hpp"
#include "services/ports/task_store.hpp"

namespace roomwise::services::testing {

/// A corridor with one station at the origin and no doors (so nothing but execute tasks and
/// charging can be offered).
inline domain::Building corridor() {
    domain::Building b;
    b.name = "corridor";
    b.stations.push_back(domain::ChargingStation{1, "s1", domain::Point2{0.0, 0.0}});
    return b;
}

/// Straight legs from the start through every goal; counts calls and can fail.
class FakePlanner final : public PathPlanner {
public:
    bool fail = false;
    mutable int calls = 0;

    absl::StatusOr<std::vector<domain::Trajectory>> plan_chain(
        domain::Pose2 from, std::span<const domain::Point2> goals) const override {
        ++calls;
        if (fail) return absl::NotFoundError("no path (fake)");
        std::vector<domain::Trajectory> legs;
        domain::Point2 at{from.x_m, from.y_m};
        for (const auto& g : goals) {
            legs.push_back({domain::Waypoint{at, {}}, domain::Waypoint{g, {}}});
            at = g;
        }
        return legs;
    }
    absl::Status check_reachable(domain::Point2, domain::Point2) const override { return absl::OkStatus(); }
};

/// A MemoryTaskStore where another server can win a claim, and whose database can go away: `before_claim` runs just before each
/// claim_execute is passed on (e.g. to claim the same tasks for another robot first).
class RacingTaskStore final : public TaskStore {
public:
    explicit RacingTaskStore(const domain::Building& b) : inner(b) {}
    memory::MemoryTaskStore inner;
    std::function<void(std::span<const domain::TaskId>)> before_claim;
    /// Another server wins the next claim (it claims the same tasks for `other` just before),
    /// or every claim when `every`. Counts the claims tried in `claims_tried`.
    void lose_claims_to(const std::string& other, const domain::Clock& clock, bool every = false) {
        before_claim = [this, other, &clock, every, lost = false](
                           std::span<const domain::TaskId> chain) mutable {
            ++claims_tried;
            if (lost && !every) return;
            lost = true;
            (void)inner.claim_execute(other, chain, clock.now(), std::chrono::seconds(60));
        };
    }
    int claims_tried = 0;
    int snapshot_loads = 0;  ///< load_snapshot calls (the SnapshotCache reuses one)
    /// While set, reads of tasks, results, renewals and requeues throw, as a store whose database is away.
    bool away = false;
    /// Every renew_lease call: (robot, until).
    std::vector<std::pair<domain::RobotId, domain::Timestamp>> renewals;

    absl::StatusOr<domain::Task> create_execute_task(const NewExecuteTask& t,
                                                     domain::Timestamp now) override {
        return inner.create_execute_task(t, now);
    }
    absl::StatusOr<std::vector<domain::Task>> create_chain(std::span<const NewExecuteTask> t,
                                                           domain::Timestamp now) override {
        return inner.create_chain(t, now);
    }
    absl::StatusOr<domain::Task> get(domain::TaskId id) override {
        check_reachable();
        return inner.get(id);
    }
    absl::StatusOr<std::vector<domain::Task>> running_tasks(const domain::RobotId& robot) override {
        check_reachable();
        return inner.running_tasks(robot);
    }
    absl::StatusOr<TaskPage> list(const TaskFilter& filter, int page_size,
                                  const std::string& page_token) override {
        check_reachable();
        return inner.list(filter, page_size, page_token);
    }
    absl::StatusOr<CancelResult> cancel(domain::TaskId id, domain::Timestamp now) override {
        return inner.cancel(id, now);
    }
    domain::AllocationSnapshot load_snapshot() override {
        ++snapshot_loads;
        return inner.load_snapshot();
    }
    absl::StatusOr<std::vector<domain::Task>> claim_execute(const domain::RobotId& robot,
                                                            std::span<const domain::TaskId> chain,
                                                            domain::Timestamp now,
                                                            std::chrono::seconds lease) override {
        if (before_claim) before_claim(chain);
        return inner.claim_execute(robot, chain, now, lease);
    }
    absl::StatusOr<domain::Task> create_and_claim_gather(const domain::RobotId& robot,
                                                         domain::DoorId door, domain::Timestamp now,
                                                         std::chrono::seconds lease) override {
        return inner.create_and_claim_gather(robot, door, now, lease);
    }
    absl::StatusOr<domain::Task> create_and_claim_charging(const domain::RobotId& robot,
                                                           domain::StationId station,
                                                           domain::Timestamp now,
                                                           std::chrono::seconds lease) override {
        return inner.create_and_claim_charging(robot, station, now, lease);
    }
    absl::StatusOr<domain::Task> record_result(
        domain::TaskId id, std::int64_t token, TaskOutcome outcome, const std::string& reason,
        domain::Timestamp now, const std::optional<domain::TaskOdometry>& odometry) override {
        check_reachable();
        return inner.record_result(id, token, outcome, reason, now, odometry);
    }
    absl::StatusOr<long> requeue_expired_leases(domain::Timestamp now) override {
        check_reachable();
        return inner.requeue_expired_leases(now);
    }
    absl::StatusOr<long> renew_lease(const domain::RobotId& robot,
                                     domain::Timestamp until) override {
        check_reachable();
        renewals.push_back({robot, until});
        return inner.renew_lease(robot, until);
    }
    [[nodiscard]] std::uint64_t changes() const override { return inner.changes(); }

private:
    void check_reachable() const {
        if (away) throw std::runtime_error("database away (fake)");
    }
};

/// Records the robot writes the services make; the api's listings are not the services'
/// business (empty, and station updates UNIMPLEMENTED).
class FakeEnvironmentStore final : public EnvironmentStore {
public:
    std::vector<domain::Room> list_rooms() override { return {}; }
    std::vector<domain::DoorState> list_doors() override { return {}; }
    std::vector<domain::StationState> list_stations() override { return {}; }
    std::vector<RobotRecord> list_robots() override { return {}; }
    std::vector<domain::OpenPossibility> list_open_possibilities(
        const OpenPossibilityFilter&) override {
        return {};
    }
    absl::Status update_station_state(domain::StationId, domain::StationStatus,
                                      const std::optional<domain::RobotId>&, double,
                                      domain::Seconds, domain::Timestamp) override {
        return absl::UnimplementedError("station updates (fake)");
    }
    absl::Status upsert_robot(const domain::RobotId& id, double battery_pct, const domain::Pose2&,
                              bool connected, domain::Timestamp) override {
        upserts.push_back({id, battery_pct, connected});
        return absl::OkStatus();
    }
    absl::StatusOr<long> update_heartbeats(std::span<const RobotHeartbeat> beats,
                                           domain::Timestamp) override {
        heartbeat_writes.emplace_back(beats.begin(), beats.end());
        return static_cast<long>(beats.size());
    }
    absl::Status set_robot_factsheet(const domain::RobotId& id,
                                     const domain::RobotFactsheet& factsheet) override {
        factsheets.emplace_back(id, factsheet);
        return absl::OkStatus();
    }
    std::vector<std::pair<domain::RobotId, domain::RobotFactsheet>> factsheets;
    struct Upsert {
        domain::RobotId id;
        double battery_pct;
        bool connected;
    };
    long mark_stale_robots_disconnected(domain::Timestamp seen_before) override {
        stale_cutoffs.push_back(seen_before);
        if (throw_on_stale) throw std::runtime_error("connection lost (fake)");
        return stale_marked;
    }
    std::vector<Upsert> upserts;
    std::vector<domain::Timestamp> stale_cutoffs;
    long stale_marked = 0;
    bool throw_on_stale = false;
    std::vector<std::vector<RobotHeartbeat>> heartbeat_writes;
};

/// FleetEvents that records the presence calls (measurements are not its business).
class FakeFleetEvents final : public FleetEvents {
public:
    struct Seen {
        domain::RobotId robot;
        double battery_pct;
        bool connected;
        std::optional<domain::TaskId> task;
    };
    absl::StatusOr<IngestOutcome> ingest(std::span<const DoorObservation> batch) override {
        return IngestOutcome{batch.size(), {}};
    }
    absl::StatusOr<ImportOutcome> import_history(const std::string&,
                                                 std::span<const HistoryReading> batch) override {
        return ImportOutcome{batch.size(), 0, {}};
    }
    absl::StatusOr<ImportOutcome> report_sensor_readings(
        const std::string&, std::span<const HistoryReading> batch) override {
        return ImportOutcome{batch.size(), 0, {}};
    }
    void count_rejected(MeasurementRejection) override {}
    void robot_heartbeat(const domain::RobotId& robot, double battery_pct,
                         domain::Pose2) override {
        heartbeats.push_back({robot, battery_pct, true, std::nullopt});
    }
    absl::Status robot_seen(const domain::RobotId& robot, double battery_pct, domain::Pose2,
                            bool connected, std::optional<domain::TaskId> task) override {
        if (throw_on_seen) throw std::runtime_error("database away (fake)");
        seen.push_back({robot, battery_pct, connected, task});
        return absl::OkStatus();
    }
    absl::Status robot_factsheet(const domain::RobotId& robot,
                                 domain::RobotFactsheet factsheet) override {
        factsheets.emplace_back(robot, std::move(factsheet));
        return absl::OkStatus();
    }
    std::vector<std::pair<domain::RobotId, domain::RobotFactsheet>> factsheets;
    absl::Status flush_heartbeats() override {
        ++flushes;
        if (throw_on_flush) throw std::runtime_error("database away (fake)");
        return absl::OkStatus();
    }
    std::vector<Seen> heartbeats;
    std::vector<Seen> seen;
    int flushes = 0;
    bool throw_on_seen = false;
    bool throw_on_flush = false;
};

}  // namespace roomwise::services::testing
