#include "memory/memory_measurement_store.hpp"

namespace roomwise::memory {

MemoryMeasurementStore::MemoryMeasurementStore(MemoryTaskStore& doors,
                                               std::chrono::minutes slot_length)
    : doors_(doors), slot_length_(slot_length) {}

bool MemoryMeasurementStore::store(domain::Measurement m, domain::Timestamp received_at) {
    if (!doors_.update_door_status(m.door_id, m.open, m.measured_at)) return false;
    m.id = static_cast<std::int64_t>(rows_.size()) + 1;
    m.received_at = received_at;
    rows_.push_back(std::move(m));
    return true;
}

std::tuple<domain::DoorId, int, long> MemoryMeasurementStore::slot_of(
    const domain::Measurement& m) const {
    // The slot in UTC: ISO weekday and slot index of the time of day (as the SQL's join).
    using namespace std::chrono;
    const auto day = floor<days>(m.measured_at);
    const int iso_weekday = static_cast<int>(std::chrono::weekday{sys_days{day}}.iso_encoding());
    const auto since_midnight = duration_cast<minutes>(m.measured_at - day);
    return {m.door_id, iso_weekday, static_cast<long>(since_midnight / slot_length_)};
}

absl::StatusOr<services::IngestReport> MemoryMeasurementStore::ingest(
    std::span<const domain::Measurement> batch, domain::Timestamp received_at) {
    std::lock_guard lock(mu_);
    services::IngestReport report;
    std::set<std::tuple<domain::DoorId, int, long>> slots;
    for (const auto& m : batch) {
        if (!store(m, received_at)) {
            ++report.unknown_door;
            continue;
        }
        ++report.stored;
        slots.insert(slot_of(m));
    }
    report.slots_updated = static_cast<long>(slots.size());
    return report;
}

absl::StatusOr<std::vector<services::ImportedMeasurement>> MemoryMeasurementStore::import_history(
    const std::string& source, std::span<const services::ImportedMeasurement> batch,
    domain::Timestamp received_at) {
    std::lock_guard lock(mu_);
    std::vector<services::ImportedMeasurement> stored;
    for (const auto& r : batch) {
        if (imported_.contains({source, r.source_id})) continue;
        domain::Measurement m;
        m.door_id = r.door_id;
        m.measured_at = r.measured_at;
        m.open = r.open;
        if (!store(m, received_at)) continue;
        imported_.insert({source, r.source_id});
        stored.push_back(r);
    }
    return stored;
}

std::vector<domain::Measurement> MemoryMeasurementStore::all() const {
    std::lock_guard lock(mu_);
    return rows_;
}

}  // namespace roomwise::memory
