#include "db/measurement_repository.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

#include "absl/strings/escaping.h"
#include "db/pg_text.hpp"
#include "db/run_transaction.hpp"
#include "domain/open_possibility_learning.hpp"
#include "domain/week_slot.hpp"
#include "services/ports/page_token.hpp"

namespace roomwise::db {
namespace {

// Arrays: $1 door ids, $2 robot ids, $3 measured_at, $4 open; $5 received_at.
// Rows for unknown doors are filtered out by the join instead of failing the batch; the doors
// of the stored rows come back (which slots to count in).
inline constexpr Statement kInsertMeasurements{
    "insert_measurements",
    "INSERT INTO measurements (door_id, robot_id, measured_at, open, received_at)"
    " SELECT m.door_id, m.robot_id, m.measured_at, m.open, $5"
    " FROM unnest($1::int[], $2::text[], $3::timestamptz[], $4::bool[])"
    "  WITH ORDINALITY AS m(door_id, robot_id, measured_at, open, ord)"
    " JOIN doors d ON d.id = m.door_id ORDER BY m.ord"
    " RETURNING door_id"};

// Adds counts to slots the repository computed (domain::week_slot_of): $1 door ids,
// $2 ISO weekdays, $3 slot starts, $4 opened, $5 total, one element per slot. Returns each
// slot's prior and new counts, from which the repository computes its possibility.
inline constexpr Statement kAddSlotCounts{
    "add_open_possibility_counts",
    "UPDATE open_possibilities op SET opened = op.opened + c.opened, total = op.total + c.total"
    " FROM unnest($1::int[], $2::smallint[], $3::time[], $4::bigint[], $5::bigint[])"
    "  AS c(door_id, weekday, slot_start, opened, total)"
    " WHERE op.door_id = c.door_id AND op.weekday = c.weekday AND op.slot_start = c.slot_start"
    " RETURNING op.door_id, op.weekday, op.slot_start, op.init_possibility, op.opened, op.total"};

// Writes possibilities the repository computed (domain::learned_possibility): $1 door ids,
// $2 ISO weekdays, $3 slot starts, $4 possibilities.
inline constexpr Statement kSetPossibilities{
    "set_open_possibilities",
    "UPDATE open_possibilities op SET possibility = p.possibility"
    " FROM unnest($1::int[], $2::smallint[], $3::time[], $4::float8[])"
    "  AS p(door_id, weekday, slot_start, possibility)"
    " WHERE op.door_id = p.door_id AND op.weekday = p.weekday AND op.slot_start = p.slot_start"};

// A door's status follows its newest measurement, never an older one arriving late.
inline constexpr Statement kUpdateDoorStatus{
    "update_door_status",
    "UPDATE doors d SET status = latest.open, last_update = latest.measured_at"
    " FROM (SELECT DISTINCT ON (door_id) door_id, measured_at, open"
    "  FROM unnest($1::int[], $2::timestamptz[], $3::bool[]) AS m(door_id, measured_at, open)"
    "  ORDER BY door_id, measured_at DESC) latest"
    " WHERE d.id = latest.door_id"
    "  AND (d.last_update IS NULL OR d.last_update <= latest.measured_at)"};

// Imported history: $1 door ids, $2 measured_at, $3 open, $4 the source's ids; $5 source,
// $6 received_at. Unknown doors are dropped by the join; an id the source sent before is kept
// once (the partial unique index of migration 0006). Returns what was stored.
inline constexpr Statement kImportMeasurements{
    "import_measurements",
    "INSERT INTO measurements (door_id, robot_id, measured_at, open, received_at, source, source_id)"
    " SELECT m.door_id, NULL, m.measured_at, m.open, $6, $5, m.source_id"
    " FROM unnest($1::int[], $2::timestamptz[], $3::bool[], $4::text[])"
    "  WITH ORDINALITY AS m(door_id, measured_at, open, source_id, ord)"
    " JOIN doors d ON d.id = m.door_id ORDER BY m.ord"
    " ON CONFLICT (source, source_id) WHERE source IS NOT NULL DO NOTHING"
    " RETURNING door_id, measured_at, open, source_id"};

inline constexpr Statement kListMeasurements{
    "list_measurements",
    "SELECT id, door_id, robot_id, measured_at, open, received_at, source FROM measurements"
    " WHERE ($1::int IS NULL OR door_id = $1) AND ($4::text IS NULL OR robot_id = $4)"
    " AND ($5::timestamptz IS NULL OR measured_at >= $5)"
    " AND id > $2 ORDER BY id LIMIT $3"};

/// What a batch adds to one slot of one door.
struct SlotCount {
    domain::DoorId door = 0;
    domain::WeekSlot slot;
    long opened = 0;
    long total = 0;
};

/// The measurements (parallel arrays) of the doors in `known` counted per slot, in slot order.
std::vector<SlotCount> count_by_slot(std::span<const int> doors,
                                     std::span<const domain::Timestamp> times,
                                     const std::vector<bool>& open, const std::set<int>& known,
                                     std::chrono::minutes slot_length) {
    std::map<std::pair<int, domain::WeekSlot>, SlotCount> by_slot;
    for (std::size_t i = 0; i < doors.size(); ++i) {
        if (!known.contains(doors[i])) continue;
        const auto slot = domain::week_slot_of(times[i], slot_length);
        auto& c = by_slot[{doors[i], slot}];
        c.door = doors[i];
        c.slot = slot;
        ++c.total;
        if (open[i]) ++c.opened;
    }
    std::vector<SlotCount> out;
    out.reserve(by_slot.size());
    for (const auto& [key, c] : by_slot) out.push_back(c);
    return out;
}

/// Adds `counts` to their slots and writes each slot's possibility from its new counts.
/// FAILED_PRECONDITION when a slot is not in the table. Returns the slots changed.
absl::StatusOr<long> learn(Transaction& tx, const std::vector<SlotCount>& counts,
                           const domain::PossibilityLearning& learning) {
    if (counts.empty()) return 0L;
    std::vector<int> doors, weekdays;
    std::vector<std::string> starts;
    std::vector<long> opened, total;
    for (const auto& c : counts) {
        doors.push_back(c.door);
        weekdays.push_back(c.slot.iso_weekday);
        starts.push_back(format_time_of_day(c.slot.start));
        opened.push_back(c.opened);
        total.push_back(c.total);
    }
    const auto r = tx.exec(kAddSlotCounts, doors, weekdays, starts, opened, total);
    if (static_cast<std::size_t>(r.size()) != counts.size()) {
        return absl::FailedPreconditionError(
            "open_possibilities has " + std::to_string(r.size()) + " of the " +
            std::to_string(counts.size()) + " slots of " +
            std::to_string(learning.slot_length.count()) +
            " minutes these measurements fall in (was the table built with other slots?)");
    }
    std::vector<int> p_doors, p_weekdays;
    std::vector<std::string> p_starts;
    std::vector<double> possibilities;
    for (auto row : r) {
        p_doors.push_back(row.get<int>(0));
        p_weekdays.push_back(row.get<int>(1));
        p_starts.push_back(format_time_of_day(row.get<std::chrono::seconds>(2)));
        possibilities.push_back(domain::learned_possibility(
            row.get<double>(3), static_cast<long>(row.get<std::int64_t>(4)),
            static_cast<long>(row.get<std::int64_t>(5)), learning.pseudo_count));
    }
    tx.exec(kSetPossibilities, p_doors, p_weekdays, p_starts, possibilities);
    return static_cast<long>(r.size());
}

}  // namespace

MeasurementRepository::MeasurementRepository(ConnectionPool& pool,
                                             domain::PossibilityLearning learning)
    : pool_(pool), learning_(learning) {
    const long m = learning_.slot_length.count();
    if (m <= 0 || 1440 % m != 0) {
        throw std::invalid_argument("slot_length must divide 1440 min, got " + std::to_string(m));
    }
    if (!(learning_.pseudo_count >= 0) || !std::isfinite(learning_.pseudo_count)) {
        throw std::invalid_argument("pseudo_count must be >= 0");
    }
}

absl::StatusOr<IngestReport> MeasurementRepository::ingest(
    std::span<const domain::Measurement> batch, domain::Timestamp received_at) {
    if (batch.empty()) return IngestReport{};
    std::vector<int> doors;
    std::vector<std::optional<std::string>> robots;
    std::vector<domain::Timestamp> times;
    std::vector<bool> open;
    doors.reserve(batch.size());
    robots.reserve(batch.size());
    times.reserve(batch.size());
    open.reserve(batch.size());
    for (const auto& m : batch) {
        doors.push_back(m.door_id);
        robots.push_back(m.robot_id);
        times.push_back(m.measured_at);
        open.push_back(m.open);
    }
    // Encode the arrays once; the three statements share them.
    const auto p_doors = to_param(doors);
    const auto p_robots = format_array(robots);
    const auto p_times = to_param(times);
    const auto p_open = to_param(open);
    return run_transaction(pool_, [&](Transaction& tx) -> absl::StatusOr<IngestReport> {
        IngestReport report;
        std::set<int> known;
        const auto stored =
            tx.exec(kInsertMeasurements, p_doors, p_robots, p_times, p_open, received_at);
        for (auto row : stored) known.insert(row.get<int>(0));
        report.stored = stored.size();
        report.unknown_door = static_cast<long>(batch.size()) - report.stored;
        auto slots =
            learn(tx, count_by_slot(doors, times, open, known, learning_.slot_length), learning_);
        if (!slots.ok()) return slots.status();
        report.slots_updated = *slots;
        tx.exec(kUpdateDoorStatus, p_doors, p_times, p_open);
        return report;
    });
}

absl::StatusOr<IngestReport> MeasurementRepository::ingest_one(const domain::Measurement& m,
                                                               domain::Timestamp received_at) {
    return ingest(std::span<const domain::Measurement>(&m, 1), received_at);
}

absl::StatusOr<std::vector<ImportedMeasurement>> MeasurementRepository::import_history(
    const std::string& source, std::span<const ImportedMeasurement> batch,
    domain::Timestamp received_at) {
    if (source.empty()) return absl::InvalidArgumentError("an import needs a source name");
    std::vector<ImportedMeasurement> stored;
    if (batch.empty()) return stored;
    std::vector<int> doors;
    std::vector<domain::Timestamp> times;
    std::vector<bool> open;
    std::vector<std::string> ids;
    for (const auto& m : batch) {
        doors.push_back(m.door_id);
        times.push_back(m.measured_at);
        open.push_back(m.open);
        ids.push_back(m.source_id);
    }
    const auto p_doors = to_param(doors);
    const auto p_times = to_param(times);
    const auto p_open = to_param(open);
    const auto p_ids = to_param(ids);
    return run_transaction(pool_, [&](Transaction& tx) -> absl::StatusOr<std::vector<ImportedMeasurement>> {
        std::vector<ImportedMeasurement> out;
        std::vector<int> s_doors;
        std::vector<domain::Timestamp> s_times;
        std::vector<bool> s_open;
        for (auto row : tx.exec(kImportMeasurements, p_doors, p_times, p_open, p_ids, source,
                                received_at)) {
            ImportedMeasurement m{row.get<std::string>(3), row.get<int>(0),
                                  row.get<domain::Timestamp>(1), row.get<bool>(2)};
            s_doors.push_back(m.door_id);
            s_times.push_back(m.measured_at);
            s_open.push_back(m.open);
            out.push_back(std::move(m));
        }
        if (!out.empty()) {
            const std::set<int> known(s_doors.begin(), s_doors.end());
            auto slots =
                learn(tx, count_by_slot(s_doors, s_times, s_open, known, learning_.slot_length),
                      learning_);
            if (!slots.ok()) return slots.status();
            tx.exec(kUpdateDoorStatus, to_param(s_doors), to_param(s_times), to_param(s_open));
        }
        return out;
    });
}

absl::StatusOr<MeasurementPage> MeasurementRepository::list_measurements(
    const MeasurementFilter& filter, int page_size, const std::string& page_token) {
    const auto page_rows = services::page_size_of(page_size, kDefaultPageSize, kMaxPageSize);
    if (!page_rows.ok()) return page_rows.status();
    const int size = *page_rows;
    std::int64_t after_id = 0;
    if (!page_token.empty()) {
        const auto id = services::decode_measurement_page_token(page_token);
        if (!id) return absl::InvalidArgumentError("invalid page_token '" + page_token + "'");
        after_id = *id;
    }
    auto conn = pool_.acquire();
    const auto r = conn->exec(kListMeasurements, filter.door_id, after_id, size + 1, filter.robot_id,
                              filter.measured_since);
    MeasurementPage page;
    for (int i = 0; i < std::min(r.size(), size); ++i) {
        const auto row = r[i];
        page.measurements.push_back(
            {row.get<std::int64_t>(0), row.get<int>(1), row.get<std::optional<std::string>>(2),
             row.get<domain::Timestamp>(3), row.get<bool>(4), row.get<domain::Timestamp>(5),
             row.get<std::optional<std::string>>(6)});
    }
    if (r.size() > size) {
        page.next_page_token = services::encode_measurement_page_token(page.measurements.back().id);
    }
    return page;
}

}  // namespace roomwise::db
