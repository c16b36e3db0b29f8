#include "memory/memory_measurement_store.hpp"

#include <algorithm>
#include <stdexcept>

#include "domain/open_possibility_learning.hpp"
#include "domain/week_slot.hpp"
#include "services/ports/page_token.hpp"

namespace roomwise::memory {

MemoryMeasurementStore::MemoryMeasurementStore(MemoryTaskStore& doors,
                                               domain::PossibilityLearning learning)
    : doors_(doors), learning_(learning) {
    const long m = learning_.slot_length.count();
    if (m <= 0 || 1440 % m != 0) {
        throw std::invalid_argument("slot_length must divide 1440 min, got " + std::to_string(m));
    }
    if (!(learning_.pseudo_count >= 0.0)) {
        throw std::invalid_argument("pseudo_count must be >= 0");
    }
}

std::optional<MemoryMeasurementStore::SlotKey> MemoryMeasurementStore::store(
    domain::Measurement m, domain::Timestamp received_at) {
    if (!doors_.update_door_status(m.door_id, m.open, m.measured_at)) return std::nullopt;
    const auto slot = domain::week_slot_of(m.measured_at, learning_.slot_length);
    const SlotKey key{m.door_id, slot.iso_weekday, slot.slot};
    auto& c = counts_[key];
    ++c.total;
    if (m.open) ++c.opened;
    m.id = static_cast<std::int64_t>(rows_.size()) + 1;
    m.received_at = received_at;
    rows_.push_back(std::move(m));
    return key;
}

absl::StatusOr<services::IngestReport> MemoryMeasurementStore::ingest(
    std::span<const domain::Measurement> batch, domain::Timestamp received_at) {
    std::lock_guard lock(mu_);
    services::IngestReport report;
    std::set<SlotKey> slots;
    for (const auto& m : batch) {
        const auto slot = store(m, received_at);
        if (!slot) {
            ++report.unknown_door;
            continue;
        }
        ++report.stored;
        slots.insert(*slot);
    }
    report.slots_updated = static_cast<long>(slots.size());
    return report;
}

absl::StatusOr<std::vector<services::ImportedMeasurement>> MemoryMeasurementStore::import_history(
    const std::string& source, std::span<const services::ImportedMeasurement> batch,
    domain::Timestamp received_at) {
    if (source.empty()) return absl::InvalidArgumentError("an import needs a source name");
    std::lock_guard lock(mu_);
    std::vector<services::ImportedMeasurement> stored;
    for (const auto& r : batch) {
        if (imported_.contains({source, r.source_id})) continue;
        domain::Measurement m;
        m.door_id = r.door_id;
        m.measured_at = r.measured_at;
        m.open = r.open;
        m.source = source;
        if (!store(m, received_at)) continue;
        imported_.insert({source, r.source_id});
        stored.push_back(r);
    }
    return stored;
}

absl::StatusOr<services::MeasurementPage> MemoryMeasurementStore::list_measurements(
    const services::MeasurementFilter& filter, int page_size, const std::string& page_token) {
    const auto page_rows = services::page_size_of(page_size, kDefaultPageSize, kMaxPageSize);
    if (!page_rows.ok()) return page_rows.status();
    const auto size = static_cast<std::size_t>(*page_rows);
    std::int64_t after_id = 0;
    if (!page_token.empty()) {
        const auto id = services::decode_measurement_page_token(page_token);
        if (!id) return absl::InvalidArgumentError("invalid page_token '" + page_token + "'");
        after_id = *id;
    }
    std::lock_guard lock(mu_);
    services::MeasurementPage page;
    // Ids are 1.. in storage order: the page starts right after the token's.
    const auto first = static_cast<std::size_t>(
        std::clamp<std::int64_t>(after_id, 0, static_cast<std::int64_t>(rows_.size())));
    for (std::size_t i = first; i < rows_.size(); ++i) {
        const auto& m = rows_[i];
        if ((filter.door_id && m.door_id != *filter.door_id) ||
            (filter.robot_id && m.robot_id != filter.robot_id) ||
            (filter.measured_since && m.measured_at < *filter.measured_since)) {
            continue;
        }
        if (page.measurements.size() == size) {
            page.next_page_token =
                services::encode_measurement_page_token(page.measurements.back().id);
            break;
        }
        page.measurements.push_back(m);
    }
    return page;
}

std::vector<domain::OpenPossibility> MemoryMeasurementStore::open_possibilities(
    const services::OpenPossibilityFilter& filter) const {
    const auto doors = doors_.doors();  // before mu_: the task store's lock is never inside ours
    const auto slot_s = std::chrono::duration_cast<std::chrono::seconds>(learning_.slot_length);
    const int slots_per_day = static_cast<int>(1440 / learning_.slot_length.count());
    std::lock_guard lock(mu_);
    std::vector<domain::OpenPossibility> out;
    for (const auto& d : doors) {
        if (filter.door_id && d.door.id != *filter.door_id) continue;
        for (int wd = 1; wd <= 7; ++wd) {
            if (filter.iso_weekday && wd != *filter.iso_weekday) continue;
            for (int slot = 0; slot < slots_per_day; ++slot) {
                domain::OpenPossibility p;
                p.door_id = d.door.id;
                p.iso_weekday = wd;
                p.slot_start = slot * slot_s;
                p.slot_end = (slot + 1) * slot_s;
                p.init_possibility = d.door.init_open_possibility;
                p.possibility = p.init_possibility;
                if (const auto it = counts_.find({d.door.id, wd, slot}); it != counts_.end()) {
                    p.opened = it->second.opened;
                    p.total = it->second.total;
                    p.possibility = domain::learned_possibility(p.init_possibility, p.opened,
                                                                p.total, learning_.pseudo_count);
                }
                out.push_back(p);
            }
        }
    }
    return out;
}

std::vector<domain::Measurement> MemoryMeasurementStore::all() const {
    std::lock_guard lock(mu_);
    return rows_;
}

}  // namespace roomwise::memory
