#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace roomwise::eval {

/// One task of a run as the results document needs it (whatever store it came from: the
/// server's ListTasks for the real fleet, the in-memory store for roomwise-whatif).
/// Times are seconds since the Unix epoch (simulated time).
struct TaskRecord {
    enum class Type { kExecute, kGather, kCharging };
    Type type = Type::kExecute;
    bool completed = false;  ///< RanToCompletion
    std::string robot_id;
    int attempts = 0;
    double created_s = 0;
    std::optional<double> start_s;
    std::optional<double> finish_s;
    std::optional<double> deadline_s;  ///< execute tasks submitted with a deadline
    bool has_odometry = false;  ///< an attempt reported odometry
    double distance_m = 0, energy_pct = 0, drive_s = 0;
};

/// What a run was (the flags of `roomwise-eval-metrics collect`).
struct RunInfo {
    std::string strategy;
    int seed = 1;
    std::string building;
    std::string mode = "real";  ///< "real" (the fleet as processes) or "fast" (roomwise-whatif)
    std::string predictor = "table";       ///< the server's --predictor
    std::string dispatch_policy = "expected";  ///< the server's --dispatch-policy
    /// The expected policy's settings (name -> value, e.g. min_attempt_p); written when not empty.
    std::map<std::string, double> policy_settings;
    int robots = 1;
    double hours = 0;           ///< simulated hours of the run (days x day hours)
    double days = 1;
    std::vector<double> day_starts;  ///< Unix seconds of each day's start; empty: one span
    double day_hours = 0;            ///< 0: no day clamping
    /// When the run ended (Unix seconds, simulated): an unfinished task whose deadline is
    /// before it missed it. Unset: the end of the last day (day_starts, day_hours), or else the
    /// last time any task of the run started or finished.
    std::optional<double> end_s;
    nlohmann::json learning_curve = nlohmann::json::array();  ///< one `learning` line per day
};

/// The metrics of one run from its tasks (docs/evaluation.md, "What the metrics mean").
[[nodiscard]] nlohmann::json run_metrics(const std::vector<TaskRecord>& tasks, const RunInfo& run);

/// The results document roomwise-eval writes per run (results/<strategy>-s<seed>.json):
/// run description, the weights used (proto JSON of v1.Weights) and `metrics`.
[[nodiscard]] nlohmann::json run_document(const RunInfo& run, const nlohmann::json& weights,
                                          const nlohmann::json& metrics);

/// One open-possibility slot: door, ISO weekday, hour of its start, learned and prior value,
/// and how many measurements it holds.
struct PossibilitySlot {
    int door_id = 0;
    int weekday = 1;
    int hour = 0;
    double possibility = 0, init_possibility = 0;
    long total = 0;
};

/// Ground truth keyed by (door, ISO weekday, hour), from the simulator's truth CSV.
using Truth = std::map<std::tuple<int, int, int>, double>;

/// Reads the truth CSV (door_id,room_id,room_kind,weekday,hour,open_probability).
[[nodiscard]] Truth read_truth_csv(const std::string& path);

/// The `learning` line: the learned slots' mean absolute error against the truth after `day`.
[[nodiscard]] nlohmann::json learning_metrics(const Truth& truth,
                                              const std::vector<PossibilitySlot>& slots, int day);

}  // namespace roomwise::eval
