#include "db/experiment_repository.hpp"

namespace roomwise::db {
namespace {

inline constexpr Statement kInsertExperiment{
    "insert_exe_rs",
    "INSERT INTO exe_rs (strategy, started_at, finished_at, weights, metrics, notes)"
    " VALUES ($1, $2, $3, $4::jsonb, $5::jsonb, $6) RETURNING id"};

}  // namespace

std::int64_t ExperimentRepository::record(const ExperimentResult& r) {
    auto conn = pool_.acquire();
    auto rows = conn->exec(kInsertExperiment, r.strategy, r.started_at, r.finished_at,
                           r.weights_json, r.metrics_json, r.notes);
    return rows[0].get<std::int64_t>(0);
}

}  // namespace roomwise::db
