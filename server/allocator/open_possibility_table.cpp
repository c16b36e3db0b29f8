#include "allocator/open_possibility_table.hpp"

#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>

#include "absl/strings/str_format.h"
#include "domain/open_possibility_learning.hpp"
#include "domain/week_slot.hpp"

namespace roomwise::allocator {
namespace {
constexpr int kDays = 7;
constexpr long kMinutesPerDay = 24 * 60;
}  // namespace

absl::Status OpenPossibilityTable::validate(const OpenPossibilityTableConfig& c) {
    const long m = c.slot_length.count();
    if (m <= 0 || kMinutesPerDay % m != 0) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "open possibility slot_length must be a positive divisor of 1440 min, got %d min", m));
    }
    if (!(c.pseudo_count >= 0.0) || !std::isfinite(c.pseudo_count)) {
        return absl::InvalidArgumentError(
            absl::StrFormat("open possibility pseudo_count must be >= 0, got %g", c.pseudo_count));
    }
    if (!(c.unknown_door_possibility >= 0.0 && c.unknown_door_possibility <= 1.0)) {
        return absl::InvalidArgumentError(
            absl::StrFormat("open possibility unknown_door_possibility must be in 0..1, got %g",
                            c.unknown_door_possibility));
    }
    return absl::OkStatus();
}

OpenPossibilityTable::OpenPossibilityTable(OpenPossibilityTableConfig config) : config_(config) {
    if (auto s = validate(config_); !s.ok()) throw std::invalid_argument(std::string(s.message()));
    slots_per_day_ = static_cast<int>(kMinutesPerDay / config_.slot_length.count());
}

std::size_t OpenPossibilityTable::cell_index(int iso_weekday, int slot) const {
    return static_cast<std::size_t>((iso_weekday - 1) * slots_per_day_ + slot);
}

int OpenPossibilityTable::slot_of(domain::Timestamp at) const {
    return domain::week_slot_of(at, config_.slot_length).slot;
}

void OpenPossibilityTable::set_prior(domain::DoorId door, double init) {
    std::unique_lock lock(mu_);
    cells_[door].assign(static_cast<std::size_t>(kDays * slots_per_day_), Cell{init, 0, 0});
}

void OpenPossibilityTable::set_priors(const domain::Building& building) {
    for (const auto& d : building.doors) set_prior(d.id, d.init_open_possibility);
}

absl::Status OpenPossibilityTable::load(const domain::OpenPossibility& row) {
    if (row.iso_weekday < 1 || row.iso_weekday > kDays) {
        return absl::InvalidArgumentError(
            absl::StrFormat("open possibility row for door %d: weekday must be 1..7, got %d",
                            row.door_id, row.iso_weekday));
    }
    const auto slot_s = std::chrono::duration_cast<std::chrono::seconds>(config_.slot_length);
    if (row.slot_start.count() < 0 || row.slot_start.count() >= 86400 ||
        row.slot_start % slot_s != std::chrono::seconds(0)) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "open possibility row for door %d: slot_start %d s is not on a %d min boundary",
            row.door_id, row.slot_start.count(), config_.slot_length.count()));
    }
    if (row.total < 0 || row.opened < 0 || row.opened > row.total) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "open possibility row for door %d: need 0 <= opened <= total, got opened %d total %d",
            row.door_id, row.opened, row.total));
    }
    if (!(row.init_possibility >= 0.0 && row.init_possibility <= 1.0)) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "open possibility row for door %d: init_possibility must be in 0..1, got %g",
            row.door_id, row.init_possibility));
    }
    std::unique_lock lock(mu_);
    auto& cells = cells_[row.door_id];
    if (cells.empty()) {
        cells.assign(static_cast<std::size_t>(kDays * slots_per_day_),
                     Cell{row.init_possibility, 0, 0});
    }
    const int slot = static_cast<int>(row.slot_start / slot_s);
    cells[cell_index(row.iso_weekday, slot)] = Cell{row.init_possibility, row.opened, row.total};
    return absl::OkStatus();
}

void OpenPossibilityTable::record(domain::DoorId door, domain::Timestamp at, bool open) {
    const auto wt = domain::week_time_of(at);
    const int slot = slot_of(at);
    std::unique_lock lock(mu_);
    auto& cells = cells_[door];
    if (cells.empty()) {
        cells.assign(static_cast<std::size_t>(kDays * slots_per_day_),
                     Cell{config_.unknown_door_possibility, 0, 0});
    }
    auto& cell = cells[cell_index(wt.iso_weekday, slot)];
    ++cell.total;
    if (open) ++cell.opened;
}

bool OpenPossibilityTable::has_door(domain::DoorId door) const {
    std::shared_lock lock(mu_);
    return cells_.contains(door);
}

double OpenPossibilityTable::possibility(domain::DoorId door, domain::Timestamp at) const {
    const auto wt = domain::week_time_of(at);
    const int slot = slot_of(at);
    std::shared_lock lock(mu_);
    const auto it = cells_.find(door);
    if (it == cells_.end()) return config_.unknown_door_possibility;
    const Cell& c = it->second[cell_index(wt.iso_weekday, slot)];
    if (config_.pseudo_count + static_cast<double>(c.total) <= 0.0) return c.init;
    return domain::learned_possibility(c.init, c.opened, c.total, config_.pseudo_count);
}

double OpenPossibilityTable::uncertainty(domain::DoorId door, domain::Timestamp at) const {
    const auto wt = domain::week_time_of(at);
    const int slot = slot_of(at);
    std::shared_lock lock(mu_);
    const auto it = cells_.find(door);
    const Cell c = it == cells_.end() ? Cell{config_.unknown_door_possibility, 0, 0}
                                      : it->second[cell_index(wt.iso_weekday, slot)];
    if (config_.pseudo_count + static_cast<double>(c.total) <= 0.0) {
        // No prior and no measurement: nothing is known (the sd of a uniform distribution).
        return std::sqrt(1.0 / 12.0);
    }
    return domain::learned_possibility_sd(c.init, c.opened, c.total, config_.pseudo_count);
}

domain::OpenPossibility OpenPossibilityTable::make_row(domain::DoorId door, int iso_weekday,
                                                       int slot, const Cell& c) const {
    const auto slot_s = std::chrono::duration_cast<std::chrono::seconds>(config_.slot_length);
    domain::OpenPossibility r;
    r.door_id = door;
    r.iso_weekday = iso_weekday;
    r.slot_start = slot_s * slot;
    r.slot_end = slot_s * (slot + 1);
    r.init_possibility = c.init;
    r.opened = c.opened;
    r.total = c.total;
    r.possibility =
        config_.pseudo_count + static_cast<double>(c.total) <= 0.0
            ? c.init
            : domain::learned_possibility(c.init, c.opened, c.total, config_.pseudo_count);
    return r;
}

std::optional<domain::OpenPossibility> OpenPossibilityTable::row(domain::DoorId door,
                                                                 domain::Timestamp at) const {
    const auto wt = domain::week_time_of(at);
    const int slot = slot_of(at);
    std::shared_lock lock(mu_);
    const auto it = cells_.find(door);
    if (it == cells_.end()) return std::nullopt;
    return make_row(door, wt.iso_weekday, slot, it->second[cell_index(wt.iso_weekday, slot)]);
}

}  // namespace roomwise::allocator
