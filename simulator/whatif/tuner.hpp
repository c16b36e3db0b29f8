#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace roomwise::whatif {

struct FleetOptions;

/// One setting the tuner may change, with the values it tries (roomwise-whatif --tune).
struct TuneParameter {
    std::string name;
    std::vector<double> values;  ///< in the order given; the start value is added if missing
};

/// The settings `roomwise-whatif --tune` knows (docs/evaluation.md, "Tuning the weights"):
///   min-attempt-p          the expected policy's attempt floor (0..1)
///   idle-min-attempt-p     the expected policy's idle-attempt floor (0..1, 0 = off)
///   observation-hold-s     how long a door's last measurement stands (s, >= 0)
///   charging-battery-pct   thresholds.charging_battery_pct (0..100)
///   reserve-battery-pct    thresholds.reserve_battery_pct (0..100)
///   execute.possibility, execute.waiting, execute.priority, execute.battery   eq. 3.2's weights
///                          (the thesis policy's; >= 0)
[[nodiscard]] const std::vector<std::string>& tunable_names();

/// Parses "name=v1,v2,...;name=..." (at least one parameter, each named once, each with at
/// least one value in its range). INVALID_ARGUMENT names the bad part.
[[nodiscard]] absl::StatusOr<std::vector<TuneParameter>> parse_tune_spec(const std::string& spec);

/// The value `name` has in `options` (the run's start point).
[[nodiscard]] double tune_value(const FleetOptions& options, const std::string& name);
/// Sets `name` to `value` in `options`. Precondition: name is one of tunable_names().
void set_tune_value(FleetOptions& options, const std::string& name, double value);

/// Coordinate search over discrete values (pure: it proposes points and is told their
/// scores; lower is better). The start point is evaluated first; then, one parameter at a
/// time, every value of that parameter with the others at the best point so far, moving to
/// the best; a round is one pass over the parameters; it stops after a round that did not
/// move, or after max_rounds. No point is proposed twice.
class CoordinateSearch {
public:
    using Point = std::vector<double>;  ///< one value per parameter, in parameter order

    /// Precondition: parameters non-empty, each with values; start has one value each.
    CoordinateSearch(std::vector<TuneParameter> parameters, Point start, int max_rounds);

    /// The points to evaluate next (none evaluated before); empty when the search is done.
    /// Every point of a batch must be reported before the next call.
    [[nodiscard]] std::vector<Point> next_batch();
    void report(const Point& point, double score);

    [[nodiscard]] bool done() const { return done_; }
    [[nodiscard]] const Point& best() const { return best_; }
    [[nodiscard]] const std::vector<TuneParameter>& parameters() const { return parameters_; }
    /// Every evaluated point and its score, in evaluation order.
    [[nodiscard]] const std::vector<std::pair<Point, double>>& evaluated() const {
        return evaluated_;
    }
    [[nodiscard]] int rounds() const { return round_; }

private:
    [[nodiscard]] std::optional<double> score_of(const Point& p) const;
    /// Moves to the best of the current parameter's line, then to the next parameter.
    void finish_line();

    std::vector<TuneParameter> parameters_;
    Point start_;
    int max_rounds_;
    Point best_;
    std::size_t parameter_ = 0;
    int round_ = 0;
    bool moved_in_round_ = false;
    bool started_ = false;
    bool in_line_ = false;  ///< pending_ is a line's batch
    bool done_ = false;
    std::vector<Point> pending_;
    std::vector<std::pair<Point, double>> evaluated_;
    std::map<Point, double> scores_;
};

/// What a tuning run's candidate achieved, the mean over its seeds.
struct TuneOutcome {
    double completed = 0.0;
    double failed_trips_per_completed = 0.0;
    double completion_mean_min = 0.0;
    double completion_p95_min = 0.0;
    double energy_per_completed_pct = 0.0;
};

/// How candidates are ranked: completion_mean_min + failed_trip_min x failed trips per
/// completed task (a wasted trip is worth that many minutes of mean completion time), lower is
/// better; a candidate completing fewer than (1 - max_completed_loss) x the start point's tasks
/// ranks after every one that does not.
struct TuneObjective {
    double failed_trip_min = 5.0;
    double max_completed_loss = 0.01;
};

/// The objective in minutes: completion_mean_min + failed_trip_min x failed trips per
/// completed task (1e9 when nothing was completed), what the ranked table shows.
[[nodiscard]] double tune_minutes(const TuneOutcome& o, const TuneObjective& objective);
/// The score CoordinateSearch minimises for `o` against the start point's `baseline`:
/// tune_minutes, plus 1e9 when `o` loses more tasks than allowed (so it ranks last).
[[nodiscard]] double tune_score(const TuneOutcome& o, const TuneOutcome& baseline,
                                const TuneObjective& objective);
/// Whether `o` keeps the completed tasks within the objective's allowed loss.
[[nodiscard]] bool tune_feasible(const TuneOutcome& o, const TuneOutcome& baseline,
                                 const TuneObjective& objective);

}  // namespace roomwise::whatif
