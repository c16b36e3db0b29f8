#pragma once

#include <chrono>
#include <mutex>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "domain/measurement.hpp"
#include "memory/memory_task_store.hpp"
#include "services/ports/measurement_store.hpp"

namespace roomwise::memory {

/// services::MeasurementStore in process memory, with the semantics of
/// db::MeasurementRepository (tests/contract/measurement_store_contract.hpp runs against both):
/// a batch stores its known doors' measurements, counts the unknown ones, counts the distinct
/// (door, weekday, slot) it touched and moves each door's status to its newest measurement
/// (in `doors`, whose snapshot the allocator reads). Imported history is stored once per
/// (source, source id). Thread-safe; nothing is persisted.
class MemoryMeasurementStore final : public services::MeasurementStore {
public:
    /// `slot_length`: the open-possibility slots (the server's --slot-minutes).
    MemoryMeasurementStore(MemoryTaskStore& doors, std::chrono::minutes slot_length);

    absl::StatusOr<services::IngestReport> ingest(std::span<const domain::Measurement> batch,
                                                  domain::Timestamp received_at) override;
    absl::StatusOr<std::vector<services::ImportedMeasurement>> import_history(
        const std::string& source, std::span<const services::ImportedMeasurement> batch,
        domain::Timestamp received_at) override;

    /// Every stored measurement, in storage order (ids from 1).
    [[nodiscard]] std::vector<domain::Measurement> all() const;

private:
    /// Stores `m` if its door is known (mu_ held); returns whether it did.
    bool store(domain::Measurement m, domain::Timestamp received_at);
    [[nodiscard]] std::tuple<domain::DoorId, int, long> slot_of(const domain::Measurement& m) const;

    MemoryTaskStore& doors_;
    std::chrono::minutes slot_length_;
    mutable std::mutex mu_;
    std::vector<domain::Measurement> rows_;
    std::set<std::pair<std::string, std::string>> imported_;  ///< (source, source id)
};

}  // namespace roomwise::memory
