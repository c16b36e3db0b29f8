#include "db/measurement_repository.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include "absl/strings/escaping.h"
#include "db/page_token.hpp"
#include "db/run_transaction.hpp"

namespace roomwise::db {
namespace {

// Arrays: $1 door ids, $2 robot ids, $3 measured_at, $4 open; $5 received_at.
// Rows for unknown doors are filtered out by the join instead of failing the batch.
inline constexpr Statement kInsertMeasurements{
    "insert_measurements",
    "INSERT INTO measurements (door_id, robot_id, measured_at, open, received_at)"
    " SELECT m.door_id, m.robot_id, m.measured_at, m.open, $5"
    " FROM unnest($1::int[], $2::text[], $3::timestamptz[], $4::bool[])"
    "  WITH ORDINALITY AS m(door_id, robot_id, measured_at, open, ord)"
    " JOIN doors d ON d.id = m.door_id ORDER BY m.ord"};

// The slot of a measurement: ISO weekday and time of day in UTC, slot_start <= t < slot_end.
// Same formula as domain::learned_possibility. $1 door ids, $2 measured_at, $3 open, $4 k.
inline constexpr Statement kUpdatePossibilities{
    "update_open_possibilities",
    "UPDATE open_possibilities op SET opened = op.opened + agg.opened,"
    " total = op.total + agg.total,"
    " possibility = ($4 * op.init_possibility + (op.opened + agg.opened))"
    "  / ($4 + (op.total + agg.total))"
    " FROM (SELECT o.door_id, o.weekday, o.slot_start,"
    "   count(*) FILTER (WHERE m.open) AS opened, count(*) AS total"
    "  FROM unnest($1::int[], $2::timestamptz[], $3::bool[]) AS m(door_id, measured_at, open)"
    "  JOIN open_possibilities o ON o.door_id = m.door_id"
    "   AND o.weekday = extract(isodow FROM m.measured_at AT TIME ZONE 'UTC')"
    "   AND o.slot_start <= (m.measured_at AT TIME ZONE 'UTC')::time"
    "   AND (m.measured_at AT TIME ZONE 'UTC')::time < o.slot_end"
    "  GROUP BY o.door_id, o.weekday, o.slot_start) agg"
    " WHERE op.door_id = agg.door_id AND op.weekday = agg.weekday"
    "  AND op.slot_start = agg.slot_start"};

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

constexpr int kDefaultPageSize = 100;
constexpr int kMaxPageSize = 5000;

}  // namespace

MeasurementRepository::MeasurementRepository(ConnectionPool& pool,
                                             MeasurementRepositoryConfig config)
    : pool_(pool), config_(config) {
    if (!(config_.prior_pseudo_count > 0)) {
        throw std::invalid_argument("prior_pseudo_count must be > 0");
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
        report.stored =
            tx.exec(kInsertMeasurements, p_doors, p_robots, p_times, p_open, received_at)
                .affected();
        report.unknown_door = static_cast<long>(batch.size()) - report.stored;
        report.slots_updated =
            tx.exec(kUpdatePossibilities, p_doors, p_times, p_open, config_.prior_pseudo_count)
                .affected();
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
            const auto a_doors = to_param(s_doors);
            const auto a_times = to_param(s_times);
            const auto a_open = to_param(s_open);
            tx.exec(kUpdatePossibilities, a_doors, a_times, a_open, config_.prior_pseudo_count);
            tx.exec(kUpdateDoorStatus, a_doors, a_times, a_open);
        }
        return out;
    });
}

absl::StatusOr<MeasurementPage> MeasurementRepository::list_measurements(
    const MeasurementFilter& filter, int page_size, const std::string& page_token) {
    if (page_size < 0) {
        return absl::InvalidArgumentError("page_size must be >= 0, got " +
                                          std::to_string(page_size));
    }
    const int size = page_size == 0 ? kDefaultPageSize : std::min(page_size, kMaxPageSize);
    std::int64_t after_id = 0;
    if (!page_token.empty()) {
        const auto id = decode_measurement_page_token(page_token);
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
        page.next_page_token = encode_measurement_page_token(page.measurements.back().id);
    }
    return page;
}

}  // namespace roomwise::db
