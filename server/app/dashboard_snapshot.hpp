#pragma once

#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "db/environment_repository.hpp"
#include "db/task_repository.hpp"
#include "domain/clock.hpp"
#include "roomwise/v1/dashboard.pb.h"
#include "services/plan_board.hpp"

namespace roomwise::app {

/// The dashboard snapshot as JSON (proto3 JSON mapping, every field printed), one line.
[[nodiscard]] std::string to_json(const v1::DashboardSnapshot& snapshot);

/// The dashboard's live snapshot (GET /events, docs/dashboard.md), built from the repositories
/// and shared by every stream: the housekeeping loop refreshes it while streams are open. The
/// newest tasks are found from a watermark (the creation time of the oldest of the last
/// kRecentTasks) so a rebuild reads only the tail of the tasks table. Thread-safe.
class DashboardFeed {
public:
    static constexpr std::size_t kRecentTasks = 50;

    /// `speed`: simulated seconds per wall second, as the clock info says; `open_streams`: how
    /// many /events streams are open (reported in the snapshot); `plans`, when given, adds each
    /// pending task's latest dispatch plan to the recent tasks.
    DashboardFeed(db::EnvironmentRepository& env, db::TaskRepository& tasks,
                  const domain::Clock& clock, double speed,
                  std::function<std::size_t()> open_streams,
                  const services::PlanBoard* plans = nullptr);

    /// The latest snapshot's JSON, built now if there is none yet (throws while the database
    /// is away, for the stream to report).
    std::string json();
    /// Rebuilds the snapshot; while the database is away the last one stays.
    void refresh();

    /// Reads the snapshot from the repositories, moving `watermark` to the oldest recent task.
    [[nodiscard]] v1::DashboardSnapshot build(std::optional<domain::Timestamp>& watermark);

private:
    db::EnvironmentRepository& env_;
    db::TaskRepository& tasks_;
    const domain::Clock& clock_;
    double speed_;
    std::function<std::size_t()> open_streams_;
    const services::PlanBoard* plans_;

    std::mutex mu_;
    std::string json_;
    std::optional<domain::Timestamp> watermark_;
};

}  // namespace roomwise::app
