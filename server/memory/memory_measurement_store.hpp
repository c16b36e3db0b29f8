#pragma once

#include <chrono>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "domain/measurement.hpp"
#include "domain/open_possibility.hpp"
#include "domain/open_possibility_learning.hpp"
#include "memory/memory_task_store.hpp"
#include "services/ports/environment_store.hpp"
#include "services/ports/measurement_store.hpp"

namespace roomwise::memory {

/// services::MeasurementStore in process memory, with the semantics of
/// db::MeasurementRepository (tests/contract/measurement_store_contract.hpp runs against both):
/// a batch stores its known doors' measurements, counts the unknown ones, counts the distinct
/// (door, weekday, slot) it touched, adds to those slots' opened/total counts and moves each
/// door's status to its newest measurement (in `doors`, whose snapshot the allocator reads).
/// Imported history is stored once per (source, source id). Thread-safe; nothing is persisted.
class MemoryMeasurementStore final : public services::MeasurementStore {
public:
    /// `learning`: the server's slots and prior (app::possibility_learning). Throws
    /// std::invalid_argument for a slot length that does not divide a day or k < 0.
    MemoryMeasurementStore(MemoryTaskStore& doors, domain::PossibilityLearning learning);

    absl::StatusOr<services::IngestReport> ingest(std::span<const domain::Measurement> batch,
                                                  domain::Timestamp received_at) override;
    absl::StatusOr<std::vector<services::ImportedMeasurement>> import_history(
        const std::string& source, std::span<const services::ImportedMeasurement> batch,
        domain::Timestamp received_at) override;
    absl::StatusOr<services::MeasurementPage> list_measurements(
        const services::MeasurementFilter& filter, int page_size,
        const std::string& page_token) override;

    /// The open-possibility table these measurements taught (every slot of every door, ordered
    /// by door, weekday, slot start), each possibility domain::learned_possibility of its
    /// counts: what services::EnvironmentStore::list_open_possibilities shows.
    [[nodiscard]] std::vector<domain::OpenPossibility> open_possibilities(
        const services::OpenPossibilityFilter& filter) const;

    /// Every stored measurement, in storage order (ids from 1).
    [[nodiscard]] std::vector<domain::Measurement> all() const;

private:
    struct Counts {
        long opened = 0;
        long total = 0;
    };
    using SlotKey = std::tuple<domain::DoorId, int, int>;  ///< door, ISO weekday, slot

    /// Stores `m` if its door is known and counts it in its slot (mu_ held); returns the slot
    /// it counted in, or nullopt for an unknown door.
    std::optional<SlotKey> store(domain::Measurement m, domain::Timestamp received_at);

    MemoryTaskStore& doors_;
    domain::PossibilityLearning learning_;
    mutable std::mutex mu_;
    std::vector<domain::Measurement> rows_;
    std::map<SlotKey, Counts> counts_;
    std::set<std::pair<std::string, std::string>> imported_;  ///< (source, source id)
};

}  // namespace roomwise::memory
