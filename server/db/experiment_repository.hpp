#pragma once

#include <cstdint>
#include <string>

#include "db/connection_pool.hpp"
#include "domain/time.hpp"

namespace roomwise::db {

/// One evaluation run (the thesis's "exe_rs" table): a strategy, its time window, the weights
/// it ran with and the metrics it produced, both as JSON documents.
struct ExperimentResult {
    std::string strategy;
    domain::Timestamp started_at{};
    domain::Timestamp finished_at{};
    std::string weights_json = "{}";
    std::string metrics_json = "{}";
    std::string notes;
};

class ExperimentRepository {
public:
    explicit ExperimentRepository(ConnectionPool& pool) : pool_(pool) {}

    /// Stores a result; returns its id. INVALID_ARGUMENT-like DatabaseError for malformed JSON.
    std::int64_t record(const ExperimentResult& result);

private:
    ConnectionPool& pool_;
};

}  // namespace roomwise::db
