#pragma once

#include <chrono>
#include <optional>
#include <shared_mutex>
#include <unordered_map>
#include <vector>

#include "absl/status/status.h"
#include "domain/building.hpp"
#include "domain/open_possibility.hpp"
#include "domain/time.hpp"

namespace roomwise::allocator {

/// Settings of an OpenPossibilityTable. Immutable; check with OpenPossibilityTable::validate.
struct OpenPossibilityTableConfig {
    /// Length of a time-of-day slot; must divide 24 h (e.g. 15, 30, 60, 120 min).
    std::chrono::minutes slot_length{60};
    /// k of the Beta prior in domain::learned_possibility (>= 0; the prior counts as k
    /// measurements).
    double pseudo_count = 4.0;
    /// Possibility of a door the table knows nothing about (0..1).
    double unknown_door_possibility = 0.5;
};

/// The thesis's open-possibility table (table 3.4) in memory: door x ISO weekday x time-of-day
/// slot (UTC, domain::week_time_of), each cell holding its prior and its opened/total counts;
/// possibility = domain::learned_possibility(init, opened, total, pseudo_count).
/// The server fills it from the database (set_prior / load) and keeps it current with
/// record(). Internally synchronised: many readers, one writer at a time.
class OpenPossibilityTable final : public domain::OpenPossibilityLookup {
public:
    /// Checks `config`; the error names the field and its value.
    [[nodiscard]] static absl::Status validate(const OpenPossibilityTableConfig& config);

    /// Precondition: validate(config).ok() (throws std::invalid_argument otherwise).
    explicit OpenPossibilityTable(OpenPossibilityTableConfig config = {});

    /// Every slot of `door` gets prior `init` (0..1) and no measurements (replaces the door).
    void set_prior(domain::DoorId door, double init);
    /// set_prior for every door of `building` with its init_open_possibility.
    void set_priors(const domain::Building& building);

    /// Loads one database row: its slot is the one containing [slot_start, slot_end).
    /// `possibility` of the row is ignored and recomputed from init/opened/total.
    /// Errors: weekday outside 1..7, slot_start not on a slot boundary of this table, counts
    /// negative or opened > total, init outside 0..1.
    absl::Status load(const domain::OpenPossibility& row);

    /// Adds one measurement of `door` taken at `at` (open or closed) to its slot. A door
    /// without a prior gets unknown_door_possibility as prior first.
    void record(domain::DoorId door, domain::Timestamp at, bool open);

    /// The learned possibility of `door` in the slot containing `at`; the config's
    /// unknown_door_possibility for a door the table does not know.
    [[nodiscard]] double possibility(domain::DoorId door, domain::Timestamp at) const override;
    /// How uncertain that possibility is: the standard deviation of the slot's Beta posterior,
    /// domain::learned_possibility_sd (0 for an infinitely strong prior, e.g. the oracle's truth);
    /// for an unknown door that of the unknown_door_possibility prior with no measurements.
    [[nodiscard]] double uncertainty(domain::DoorId door, domain::Timestamp at) const;

    /// The row for `door` in the slot containing `at` (to write back to the database), or
    /// nullopt for an unknown door.
    [[nodiscard]] std::optional<domain::OpenPossibility> row(domain::DoorId door,
                                                             domain::Timestamp at) const;

    /// Whether the table has a prior for `door` (every door of the building once set_priors ran).
    [[nodiscard]] bool has_door(domain::DoorId door) const;

    /// Slots per day (1440 min / slot_length).
    [[nodiscard]] int slots_per_day() const { return slots_per_day_; }
    /// Index of the slot containing `at` in its day, 0..slots_per_day()-1.
    [[nodiscard]] int slot_of(domain::Timestamp at) const;
    [[nodiscard]] const OpenPossibilityTableConfig& config() const { return config_; }

private:
    struct Cell {
        double init = 0.5;
        long opened = 0;
        long total = 0;
    };
    [[nodiscard]] std::size_t cell_index(int iso_weekday, int slot) const;
    [[nodiscard]] domain::OpenPossibility make_row(domain::DoorId door, int iso_weekday, int slot,
                                                   const Cell& cell) const;

    OpenPossibilityTableConfig config_;
    int slots_per_day_ = 24;
    mutable std::shared_mutex mu_;
    std::unordered_map<domain::DoorId, std::vector<Cell>> cells_;  ///< 7 * slots_per_day_ each
};

}  // namespace roomwise::allocator
