#include "eval_results/run_results.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace roomwise::eval {
namespace {

using nlohmann::json;

double percentile(std::vector<double> v, double q) {
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    const double pos = q * (v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const auto hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (v[hi] - v[lo]) * (pos - lo);
}

}  // namespace

json run_metrics(const std::vector<TaskRecord>& tasks, const RunInfo& run) {
    using Type = TaskRecord::Type;
    long submitted = 0, completed = 0, attempted = 0, first_attempt = 0, failed_trips = 0;
    long gather_done = 0, charging_done = 0;
    double charging_s = 0, gathering_s = 0;
    // Odometry (docs/evaluation.md): what the robots reported driving, every attempt included.
    struct Drive {
        double distance_m = 0, energy_pct = 0, drive_s = 0;
        void add(const TaskRecord& t) {
            distance_m += t.distance_m;
            energy_pct += t.energy_pct;
            drive_s += t.drive_s;
        }
    };
    Drive on_completed, on_uncompleted, on_gather, on_charging;
    long completed_with_odometry = 0, completed_with_distance = 0;
    double plugged_s = 0;  // charging tasks: time at the station (the task's time minus driving)
    std::vector<double> completion_s;
    // Per measured day (the day the task was submitted): first-attempt success day by day.
    struct DayCount {
        long submitted = 0, attempted = 0, first_attempt = 0, completed = 0, failed_trips = 0;
    };
    std::vector<DayCount> per_day;
    std::map<std::string, std::vector<std::pair<double, double>>> busy;  // per robot intervals
    // The run's clock: simulated seconds inside the measured days only, so a task carried over
    // to the next day does not count the night (or the weekend) as waiting.
    const auto& day_starts = run.day_starts;
    const double day_s = run.day_hours > 0 ? run.day_hours * 3600.0 : INFINITY;
    const auto run_clock = [&](double t) {
        if (day_starts.empty()) return t;
        std::size_t i = 0;
        while (i + 1 < day_starts.size() && t >= day_starts[i + 1]) ++i;
        return static_cast<double>(i) * day_s + std::clamp(t - day_starts[i], 0.0, day_s);
    };
    per_day.resize(std::max<std::size_t>(1, day_starts.size()));
    const auto day_of = [&](double t) {
        std::size_t i = 0;
        while (i + 1 < day_starts.size() && t >= day_starts[i + 1]) ++i;
        return i;
    };
    for (const auto& t : tasks) {
        const bool done = t.completed;
        const double start = t.start_s.value_or(0.0), finish = t.finish_s.value_or(0.0);
        // Durations on the run's clock: a task held at a day's end and ended when the server
        // restarts for the next day (a lease expiry) does not count the night or the week.
        const double run_start = run_clock(start), run_finish = run_clock(finish);
        if (done && t.start_s) busy[t.robot_id].push_back({run_start, run_finish});
        if (t.type == Type::kExecute) {
            (done ? on_completed : on_uncompleted).add(t);
            if (done && t.has_odometry) ++completed_with_odometry;
            if (done && t.distance_m > 0) ++completed_with_distance;
        } else if (t.type == Type::kCharging) {
            on_charging.add(t);
            if (t.start_s && t.finish_s) {
                plugged_s += std::max(0.0, run_finish - run_start - t.drive_s);
            }
        } else if (t.type == Type::kGather) {
            on_gather.add(t);
        }
        if (t.type == Type::kExecute) {
            ++submitted;
            failed_trips += t.attempts;
            if (done || t.attempts > 0) ++attempted;
            auto& pd = per_day[day_of(t.created_s)];
            ++pd.submitted;
            pd.failed_trips += t.attempts;
            if (done || t.attempts > 0) ++pd.attempted;
            if (done) {
                ++pd.completed;
                if (t.attempts == 0) ++pd.first_attempt;
            }
            if (done) {
                ++completed;
                if (t.attempts == 0) ++first_attempt;
                completion_s.push_back(run_clock(finish) - run_clock(t.created_s));
            }
        } else if (done && t.type == Type::kCharging) {
            ++charging_done;
            charging_s += run_finish - run_start;
        } else if (done && t.type == Type::kGather) {
            ++gather_done;
            gathering_s += run_finish - run_start;
        }
    }
    // Deadlines (issue 18): a task finished after its deadline, or unfinished when the run ended
    // with the deadline passed, missed it.
    double end_s = -INFINITY;
    if (run.end_s) {
        end_s = *run.end_s;
    } else if (!day_starts.empty() && run.day_hours > 0) {
        end_s = day_starts.back() + run.day_hours * 3600.0;
    } else {
        for (const auto& t : tasks) {
            end_s = std::max({end_s, t.created_s, t.start_s.value_or(-INFINITY),
                              t.finish_s.value_or(-INFINITY)});
        }
    }
    long deadline_tasks = 0, deadline_misses = 0;
    for (const auto& t : tasks) {
        if (t.type != Type::kExecute || !t.deadline_s) continue;
        ++deadline_tasks;
        const bool late = t.completed ? t.finish_s.value_or(INFINITY) > *t.deadline_s
                                      : *t.deadline_s < end_s;
        if (late) ++deadline_misses;
    }
    // Busy time: the union of each robot's task intervals (a chain's tasks share a start).
    double busy_s = 0;
    for (auto& [robot, iv] : busy) {
        std::sort(iv.begin(), iv.end());
        double cur_s = -INFINITY, cur_e = -INFINITY;
        for (const auto& [s, e] : iv) {
            if (s > cur_e) {
                if (cur_e > cur_s) busy_s += cur_e - cur_s;
                cur_s = s;
                cur_e = e;
            } else {
                cur_e = std::max(cur_e, e);
            }
        }
        if (cur_e > cur_s) busy_s += cur_e - cur_s;
    }
    const int robots = run.robots;
    const double hours = run.hours;
    const double robot_s = robots * hours * 3600.0;
    double mean = 0;
    for (double c : completion_s) mean += c;
    if (!completion_s.empty()) mean /= completion_s.size();

    const json& curve = run.learning_curve;
    // Day by day (by submission): the learning should show in later days' first attempts. The
    // MAE of the day's own weekday slots (after the day) comes from the learning log.
    json days_json = json::array();
    for (std::size_t d = 0; d < per_day.size(); ++d) {
        const auto& c = per_day[d];
        json day = {{"day", d + 1},
                    {"execute_submitted", c.submitted},
                    {"execute_completed", c.completed},
                    {"first_attempt_success", c.attempted ? double(c.first_attempt) / c.attempted : NAN},
                    {"failed_trips_per_completed", c.completed ? double(c.failed_trips) / c.completed : NAN}};
        if (d < day_starts.size()) {
            // ISO weekday of the day's start (1970-01-01 was a Thursday).
            const long days_since_epoch = static_cast<long>(std::floor(day_starts[d] / 86400.0));
            const int weekday = static_cast<int>(((days_since_epoch + 3) % 7 + 7) % 7) + 1;
            day["weekday"] = weekday;
            if (d < curve.size() && weekday <= 5 && curve[d].contains("mae_working_hours_by_weekday")) {
                day["mae_day_weekday"] = curve[d]["mae_working_hours_by_weekday"][weekday - 1];
                day["mae_prior_day_weekday"] = curve[d]["mae_prior_working_hours_by_weekday"][weekday - 1];
            }
        }
        days_json.push_back(day);
    }
    const double fleet_distance = on_completed.distance_m + on_uncompleted.distance_m +
                                  on_gather.distance_m + on_charging.distance_m;
    const double fleet_energy = on_completed.energy_pct + on_uncompleted.energy_pct +
                                on_gather.energy_pct + on_charging.energy_pct;
    const double fleet_drive = on_completed.drive_s + on_uncompleted.drive_s + on_gather.drive_s +
                               on_charging.drive_s;
    const auto per_completed = [&](double v) { return completed ? v / completed : NAN; };
    const double days = std::max(1.0, run.days);
    const double idle_h = std::max(0.0, hours - (fleet_drive + plugged_s) / 3600.0 / robots);
    return {
        {"distance_per_completed_m", per_completed(fleet_distance)},
        {"energy_per_completed_pct", per_completed(fleet_energy)},
        {"drive_per_completed_s", per_completed(fleet_drive)},
        {"distance_completed_tasks_m", on_completed.distance_m},
        {"distance_uncompleted_tasks_m", on_uncompleted.distance_m},
        {"distance_gather_m", on_gather.distance_m},
        {"distance_charging_m", on_charging.distance_m},
        {"fleet_distance_m", fleet_distance},
        {"fleet_energy_pct", fleet_energy},
        {"completed_with_odometry", completed_with_odometry},
        {"completed_with_distance", completed_with_distance},
        {"driving_h_per_robot_day", fleet_drive / 3600.0 / robots / days},
        {"charging_h_per_robot_day", plugged_s / 3600.0 / robots / days},
        {"gathering_h_per_robot_day", gathering_s / 3600.0 / robots / days},
        {"idle_h_per_robot_day", idle_h / days},
        {"execute_submitted", submitted},
        {"execute_completed", completed},
        {"execute_attempted", attempted},
        {"first_attempt_success", attempted ? double(first_attempt) / attempted : NAN},
        {"failed_trips", failed_trips},
        {"failed_trips_per_completed", completed ? double(failed_trips) / completed : NAN},
        {"deadline_tasks", deadline_tasks},
        {"deadline_misses", deadline_misses},
        {"completion_mean_s", completion_s.empty() ? NAN : mean},
        {"completion_p50_s", percentile(completion_s, 0.5)},
        {"completion_p95_s", percentile(completion_s, 0.95)},
        {"completion_p25_s", percentile(completion_s, 0.25)},
        {"completion_p75_s", percentile(completion_s, 0.75)},
        {"charging_tasks", charging_done},
        {"gather_tasks", gather_done},
        {"charging_share", charging_s / robot_s},
        {"gathering_share", gathering_s / robot_s},
        {"idle_share", idle_h / hours},
        {"busy_union_share", busy_s / robot_s},
        {"learning_curve", curve},
        {"per_day", days_json},
    };
}

json run_document(const RunInfo& run, const json& weights, const json& metrics) {
    json out = {{"strategy", run.strategy},
            {"seed", run.seed},
            {"building", run.building},
            {"mode", run.mode},
            {"predictor", run.predictor},
            {"dispatch_policy", run.dispatch_policy},
            {"robots", run.robots},
            {"hours", run.hours},
            {"days", run.learning_curve.size()},
            {"weights", weights},
            {"metrics", metrics}};
    if (!run.policy_settings.empty()) out["policy_settings"] = run.policy_settings;
    return out;
}

Truth read_truth_csv(const std::string& path) {
    Truth truth;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        int door, room, weekday, hour;
        char kind[64];
        double p;
        if (std::sscanf(line.c_str(), "%d,%d,%63[^,],%d,%d,%lf", &door, &room, kind, &weekday,
                        &hour, &p) == 6) {
            truth[{door, weekday, hour}] = p;
        }
    }
    return truth;
}

json learning_metrics(const Truth& truth, const std::vector<PossibilitySlot>& slots, int day) {
    double sum = 0, sum_w = 0, sum_prior_w = 0;
    long n = 0, n_w = 0, measured_w = 0, measurements_w = 0;
    // The same per working weekday (Monday = index 0): a day's measurements only move the slots
    // of its own weekday, so the error over all working days dilutes one day's learning by five.
    std::vector<double> sum_wd(5, 0), sum_prior_wd(5, 0);
    std::vector<long> n_wd(5, 0);
    for (const auto& row : slots) {
        const int hour = row.hour;
        auto it = truth.find({row.door_id, row.weekday, hour});
        if (it == truth.end()) continue;
        sum += std::abs(row.possibility - it->second);
        ++n;
        // Working hours of working days: the slots the evaluation's days cover.
        if (row.weekday <= 5 && hour >= 8 && hour < 18) {
            sum_w += std::abs(row.possibility - it->second);
            sum_prior_w += std::abs(row.init_possibility - it->second);
            ++n_w;
            sum_wd[row.weekday - 1] += std::abs(row.possibility - it->second);
            sum_prior_wd[row.weekday - 1] += std::abs(row.init_possibility - it->second);
            ++n_wd[row.weekday - 1];
            if (row.total > 0) {
                ++measured_w;
                measurements_w += row.total;
            }
        }
    }
    json by_wd = json::array(), prior_by_wd = json::array();
    for (int d = 0; d < 5; ++d) {
        by_wd.push_back(n_wd[d] ? sum_wd[d] / n_wd[d] : NAN);
        prior_by_wd.push_back(n_wd[d] ? sum_prior_wd[d] / n_wd[d] : NAN);
    }
    return {{"day", day},
            {"mae_working_hours_by_weekday", by_wd},
            {"mae_prior_working_hours_by_weekday", prior_by_wd},
            {"mae_all_slots", n ? sum / n : NAN},
            {"mae_working_hours", n_w ? sum_w / n_w : NAN},
            {"mae_prior_working_hours", n_w ? sum_prior_w / n_w : NAN},
            // How much the model has to go on: working-hour slots with a measurement, and the
            // mean number of measurements in those.
            {"measured_working_slots", measured_w},
            {"measurements_per_measured_slot",
             measured_w ? double(measurements_w) / measured_w : NAN}};
}

}  // namespace roomwise::eval
