#include "services/fleet_recorder.hpp"

#include <string>
#include <utility>

namespace roomwise::services {

FleetRecorder::FleetRecorder(MeasurementStore& measurements, EnvironmentStore& env,
                             allocator::OpenPossibilityTable& table, const domain::Clock& clock,
                             Options options)
    : measurements_(measurements),
      env_(env),
      table_(table),
      clock_(clock),
      options_(std::move(options)) {}

absl::StatusOr<IngestOutcome> FleetRecorder::ingest(std::span<const DoorObservation> batch) {
    IngestOutcome outcome;
    Pending me;
    const auto now = clock_.now();
    for (const auto& o : batch) {
        if (auto verdict = admit_measurement(o.door_id, table_.has_door(o.door_id), o.measured_at,
                                             now, options_.admission)) {
            count_rejected(verdict->reason);
            outcome.rejected.push_back({o.measurement_id, verdict->reason, std::move(verdict->message)});
            continue;
        }
        me.batch.push_back(o);
    }
    {
        std::lock_guard lock(mu_);
        for (const auto& o : me.batch) {
            if (o.measurement_id != 0) {
                const auto it = seen_.find(o.robot_id);
                if (it != seen_.end() && it->second.contains(o.measurement_id)) continue;
            }
            domain::Measurement m;
            m.door_id = o.door_id;
            m.robot_id = o.robot_id;
            m.measured_at = o.measured_at;
            m.open = o.open;
            me.fresh.push_back(m);
        }
    }
    if (me.fresh.empty()) return outcome;
    // Group commit: queue, and whoever finds no transaction running takes the whole queue.
    std::unique_lock lock(group_mu_);
    queue_.push_back(&me);
    while (!me.done) {
        if (leader_) {
            group_cv_.wait(lock);
            continue;
        }
        leader_ = true;
        std::vector<Pending*> group;
        group.swap(queue_);
        lock.unlock();
        commit_group(group);
        lock.lock();
        for (auto* p : group) p->done = true;
        leader_ = false;
        group_cv_.notify_all();
    }
    if (me.error) std::rethrow_exception(me.error);  // e.g. services::StoreUnavailable
    if (!me.status.ok()) return me.status;
    outcome.stored = me.fresh.size();
    return outcome;
}

void FleetRecorder::commit_group(const std::vector<Pending*>& group) {
    std::vector<domain::Measurement> all;
    for (const auto* p : group) all.insert(all.end(), p->fresh.begin(), p->fresh.end());
    absl::StatusOr<IngestReport> report;
    std::exception_ptr error;
    try {
        report = measurements_.ingest(all, clock_.now());
    } catch (...) {
        error = std::current_exception();
    }
    if (error || !report.ok()) {
        for (auto* p : group) {
            p->error = error;
            if (!error) p->status = report.status();
        }
        return;
    }
    std::lock_guard lock(mu_);
    for (const auto& m : all) table_.record(m.door_id, m.measured_at, m.open);
    if (options_.on_stored) options_.on_stored(all);
    for (const auto* p : group) {
        for (const auto& o : p->batch) {
            if (o.measurement_id == 0) continue;
            seen_.try_emplace(o.robot_id, kRememberPerRobot).first->second.add(o.measurement_id);
        }
    }
    ingested_ += static_cast<std::uint64_t>(report->stored);
}

void FleetRecorder::robot_heartbeat(const domain::RobotId& robot, double battery_pct,
                                    domain::Pose2 pose) {
    std::lock_guard lock(heartbeat_mu_);
    heartbeats_[robot] = {robot, battery_pct, pose};
}

absl::Status FleetRecorder::flush_heartbeats() {
    std::vector<RobotHeartbeat> beats;
    {
        std::lock_guard lock(heartbeat_mu_);
        beats.reserve(heartbeats_.size());
        for (auto& [id, b] : heartbeats_) beats.push_back(std::move(b));
        heartbeats_.clear();
    }
    auto n = env_.update_heartbeats(beats, clock_.now());
    return n.ok() ? absl::OkStatus() : n.status();
}

absl::Status FleetRecorder::robot_seen(const domain::RobotId& robot, double battery_pct,
                                       domain::Pose2 pose, bool connected,
                                       std::optional<domain::TaskId>) {
    {
        // A heartbeat noted before this (a disconnect, say) must not overwrite it later.
        std::lock_guard lock(heartbeat_mu_);
        heartbeats_.erase(robot);
    }
    return env_.upsert_robot(robot, battery_pct, pose, connected, clock_.now());
}

absl::Status FleetRecorder::robot_factsheet(const domain::RobotId& robot,
                                            domain::RobotFactsheet factsheet) {
    factsheet.received_at = clock_.now();
    return env_.set_robot_factsheet(robot, factsheet);
}

absl::StatusOr<ImportOutcome> FleetRecorder::import_history(const std::string& source,
                                                            std::span<const HistoryReading> batch) {
    return store_sourced(source, batch, MeasurementOrigin::kHistory);
}

absl::StatusOr<ImportOutcome> FleetRecorder::report_sensor_readings(
    const std::string& sensor, std::span<const HistoryReading> batch) {
    return store_sourced(std::string(kSensorSourcePrefix) + sensor, batch,
                         MeasurementOrigin::kLive);
}

absl::StatusOr<ImportOutcome> FleetRecorder::store_sourced(const std::string& source,
                                                           std::span<const HistoryReading> batch,
                                                           MeasurementOrigin origin) {
    ImportOutcome outcome;
    const auto now = clock_.now();
    std::vector<ImportedMeasurement> admitted;
    for (const auto& r : batch) {
        if (auto verdict = admit_measurement(r.door_id, table_.has_door(r.door_id), r.measured_at,
                                             now, options_.admission, origin)) {
            count_rejected(verdict->reason);
            outcome.rejected.push_back({r.id, verdict->reason, std::move(verdict->message)});
            continue;
        }
        admitted.push_back({r.id, r.door_id, r.measured_at, r.open});
    }
    if (admitted.empty()) return outcome;
    auto stored = measurements_.import_history(source, admitted, now);
    if (!stored.ok()) return stored.status();
    std::vector<domain::Measurement> fresh;
    fresh.reserve(stored->size());
    for (const auto& m : *stored) fresh.push_back({0, m.door_id, std::nullopt, m.measured_at, m.open, now});
    {
        std::lock_guard lock(mu_);
        for (const auto& m : fresh) table_.record(m.door_id, m.measured_at, m.open);
        if (options_.on_stored) options_.on_stored(fresh);
        ingested_ += fresh.size();
    }
    outcome.stored = fresh.size();
    outcome.duplicates = admitted.size() - fresh.size();
    return outcome;
}

void FleetRecorder::count_rejected(MeasurementRejection reason) {
    rejected_[static_cast<std::size_t>(reason)].fetch_add(1);
}

std::uint64_t FleetRecorder::rejected(MeasurementRejection reason) const {
    return rejected_[static_cast<std::size_t>(reason)].load();
}

std::uint64_t FleetRecorder::ingested() const {
    std::lock_guard lock(mu_);
    return ingested_;
}

}  // namespace roomwise::services
