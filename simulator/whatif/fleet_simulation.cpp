#include "whatif/fleet_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "absl/strings/str_cat.h"
#include "domain/corridor_points.hpp"
#include "prediction/building_predictor_config.hpp"
#include "prediction/predictor_factory.hpp"
#include "services/chain_result.hpp"
#include "simulator/charging_station.hpp"
#include "simulator/door_simulator.hpp"
#include "simulator/workload.hpp"
#include "whatif/oracle_rows.hpp"
#include "whatif/strategy.hpp"

namespace roomwise::whatif {
namespace {

using Seconds = std::chrono::duration<double>;

domain::Timestamp after(domain::Timestamp t, Seconds d) {
    return t + std::chrono::duration_cast<domain::Duration>(d);
}

domain::StationStatus to_domain(sim::StationState s) {
    switch (s) {
        case sim::StationState::kFree: return domain::StationStatus::kFree;
        case sim::StationState::kCharging: return domain::StationStatus::kCharging;
        case sim::StationState::kChargingFinished: return domain::StationStatus::kChargingFinished;
    }
    return domain::StationStatus::kFree;
}

agent::TaskKind kind_of(domain::TaskType t) {
    switch (t) {
        case domain::TaskType::kGatherEnvironmentInfo: return agent::TaskKind::kGather;
        case domain::TaskType::kCharging: return agent::TaskKind::kCharging;
        case domain::TaskType::kExecute: return agent::TaskKind::kExecute;
    }
    return agent::TaskKind::kExecute;
}

/// What the robot receives for an assignment (the TaskGoal the server sends, as the agent reads
/// it: api fill_goal + agent from_proto, without the wire).
agent::TaskAssignment assignment_for_robot(const services::Assignment& a) {
    agent::TaskAssignment t;
    for (const auto& task : a.tasks) t.task_ids.push_back(task.id);
    t.kind = a.tasks.empty() ? agent::TaskKind::kExecute : kind_of(a.tasks.front().type);
    for (std::size_t i = 0; i < a.goals.size(); ++i) {
        const auto& g = a.goals[i];
        agent::TaskGoalPoint p;
        p.task_id = g.task_id.value_or(0);
        p.point = g.position;
        p.expected_arrival = g.expected_arrival;
        p.door_id = i < a.goal_doors.size() && a.goal_doors[i] ? *a.goal_doors[i] : 0;
        t.goals.push_back(p);
    }
    for (const auto& w : a.path) t.path.push_back(w.position);
    t.attempt_token = a.attempt_token;
    t.station_id = a.station.value_or(0);
    t.door_id = a.door.value_or(0);
    t.charge_to_pct = a.charge_to_pct > 0.0 ? a.charge_to_pct : 100.0;
    if (t.task_ids.empty()) {
        for (const auto& goal : t.goals) t.task_ids.push_back(goal.task_id);
    }
    return t;
}

/// The server's prediction settings for its config (app::predictor_config_for).
prediction::PredictorConfig predictor_config(const app::Config& c, const domain::Building& b) {
    return prediction::building_predictor_config(b, app::possibility_learning(c));
}

double unix_s(domain::Timestamp t) {
    return std::chrono::duration<double>(t.time_since_epoch()).count();
}

}  // namespace

struct FleetSimulation::Robot {
    std::string id;
    std::unique_ptr<agent::RobotCore> core;
    domain::Timestamp next_request{};
    bool idle = false;  ///< the last answer was "no task": a submission may nudge it
    std::optional<agent::TaskAssignment> incoming;  ///< an answer on its way
    int incoming_ticks = 0;
    std::optional<int> station;  ///< the station it is charging at
    std::optional<agent::TaskAssignment> running;  ///< what it works on (for the attempt trace)
    domain::Timestamp started{};
    std::optional<bool> door_seen_open;  ///< the store's view of the first door when sent
    double door_seen_age_s = 0.0;
};

absl::StatusOr<std::unique_ptr<FleetSimulation>> FleetSimulation::create(
    const world::World& world, const sim::DoorSchedule& schedule, FleetOptions options) {
    if (auto w = weights_for(options.strategy, options.weights); !w.ok()) return w.status();
    const auto& c = options.server;
    if (const auto name = app::effective_predictor(c, is_oracle(options.strategy));
        name != "table") {
        if (is_oracle(options.strategy)) {
            return absl::InvalidArgumentError(absl::StrCat(
                "the oracle allocates with the ground truth through the table; it needs "
                "predictor table, got '", name, "'"));
        }
        if (auto m = prediction::make_predictor(name, predictor_config(c, world.building));
            !m.ok()) {
            return m.status();
        }
    }
    if (is_oracle(options.strategy) &&
        app::possibility_learning(c).slot_length != std::chrono::hours(1)) {
        return absl::InvalidArgumentError("the oracle needs hourly slots (slot-minutes 60)");
    }
    if (options.robots < 1 || !(options.day_hours > 0) || !(options.speed > 0) ||
        options.rate_per_hour < 0) {
        return absl::InvalidArgumentError(absl::StrCat(
            "need robots >= 1 (got ", options.robots, "), day hours > 0 (", options.day_hours,
            "), speed > 0 (", options.speed, ") and rate >= 0 (", options.rate_per_hour, ")"));
    }
    if (!(options.deadline_fraction >= 0 && options.deadline_fraction <= 1) ||
        !(options.deadline_min > 0)) {
        return absl::InvalidArgumentError(absl::StrCat(
            "need deadline fraction in [0, 1] (got ", options.deadline_fraction,
            ") and deadline minutes > 0 (", options.deadline_min, ")"));
    }
    return std::unique_ptr<FleetSimulation>(new FleetSimulation(world, schedule, std::move(options)));
}

FleetSimulation::~FleetSimulation() = default;

FleetSimulation::FleetSimulation(const world::World& world, const sim::DoorSchedule& schedule,
                                 FleetOptions options)
    : world_(world),
      schedule_(schedule),
      options_(std::move(options)),
      clock_(domain::Timestamp{}),
      model_(*weights_for(options_.strategy, options_.weights)) {
    // The server's wiring (app/server_app.cpp), with the in-memory stores for PostgreSQL.
    const auto& config = options_.server;
    planner::PlannerConfig pc;
    pc.robot_radius_m = world_.robot.radius_m.value_or(config.robot_radius_m);
    pc.speed_mps = config.robot_speed_mps;
    pc.turn_rate_radps = config.robot_turn_rate_radps;
    pc.battery = {config.battery_w_position, config.battery_w_angle};
    pc.seed = config.planner_seed;
    // Idle robots here ask again from where they stand: remembering a search's target costs
    // answers those batches without routing (the same bits; off in the server, whose requests
    // come from new poses).
    pc.roadmap.max_costs_per_search = 4096;
    // The server's 256 search trees, not more: 2,048 saved ~11 % of the searches but doubled
    // malloc's time (a fragmented heap: _int_malloc 8 -> 17 % of the bench), a net loss.
    planner_ = std::make_unique<planner::Planner>(world_, pc);

    // How the possibilities are learned: the one value the server gives its stores and table
    // (app::possibility_learning), also for the in-memory measurement store below.
    const auto learning = app::possibility_learning(config);
    const bool oracle = is_oracle(options_.strategy);
    allocator::OpenPossibilityTableConfig tc;
    tc.slot_length = learning.slot_length;
    tc.pseudo_count = oracle ? 1e12 : learning.pseudo_count;
    table_ = std::make_unique<allocator::OpenPossibilityTable>(tc);
    table_->set_priors(world_.building);
    if (oracle) {
        for (const auto& row : oracle_rows(sim::ground_truth(schedule_, world_.building))) {
            (void)table_->load(row);
        }
        // The database goes on learning under the oracle; the learning metrics read that.
        allocator::OpenPossibilityTableConfig learned = tc;
        learned.pseudo_count = learning.pseudo_count;
        learned_ = std::make_unique<allocator::OpenPossibilityTable>(learned);
        learned_->set_priors(world_.building);
    }
    if (const auto name = app::effective_predictor(config, oracle); name != "table") {
        auto model = prediction::make_predictor(name,
                                                predictor_config(config, world_.building));
        predictor_ = std::make_unique<prediction::SharedPredictor>(std::move(*model));
        predictor_->rebuild({});
    }
    // The server's allocator settings (app::allocator_config), the dispatch policy among them.
    allocator_ = std::make_unique<allocator::Allocator>(world_.building, *planner_, lookup(),
                                                        app::allocator_config(config));

    store_ = std::make_unique<memory::MemoryTaskStore>(world_.building);
    measurements_ = std::make_unique<memory::MemoryMeasurementStore>(*store_, learning);
    env_ = std::make_unique<memory::MemoryEnvironmentStore>(world_.building, *store_,
                                                            *measurements_);

    services::Dispatcher::Options dopt;
    // The server's lease at this speed: at least 5 s of wall time (app/server_app.cpp).
    const double lease_s = options_.speed > 1.0
                               ? std::max(config.lease_seconds, 5.0 * options_.speed)
                               : config.lease_seconds;
    dopt.lease = std::chrono::seconds(static_cast<long>(lease_s));
    // One request at a time: every request loads its own snapshot, so a decision sees every
    // measurement stored before it (the server shares loads among concurrent requests for up
    // to 100 ms of wall time, which here would be an arbitrary stretch of simulated time).
    dopt.snapshot_max_age = std::chrono::milliseconds(0);
    dopt.idle_retry_floor =
        std::chrono::seconds(static_cast<long>(std::ceil(options_.idle_retry_floor_s)));
    dispatcher_ = std::make_unique<services::Dispatcher>(
        *store_, *allocator_, *planner_, world_.building, clock_,
        [this] { return model_; }, dopt);
    submission_ =
        std::make_unique<services::TaskSubmission>(*store_, world_, *planner_, clock_);
    services::FleetRecorder::Options ropt;
    ropt.admission.max_ahead = std::chrono::seconds(config.measurement_max_future_s);
    ropt.admission.horizon = config.measurement_horizon;
    ropt.on_stored = [this](std::span<const domain::Measurement> stored) {
        counters_.measurements += stored.size();
        if (predictor_) predictor_->observe(stored);
        if (learned_) {
            for (const auto& m : stored) learned_->record(m.door_id, m.measured_at, m.open);
        }
    };
    recorder_ = std::make_unique<services::FleetRecorder>(*measurements_, *env_, *table_, clock_,
                                                          ropt);
}

const domain::OpenPossibilityLookup& FleetSimulation::lookup() const {
    if (predictor_) return *predictor_;
    return *table_;
}

void FleetSimulation::submit(const std::vector<domain::Point2>& points, int priority,
                             std::optional<domain::Timestamp> deadline) {
    ++counters_.submissions;
    std::size_t created = 0;
    if (points.size() == 1) {
        services::ExecuteRequest req;
        req.target = {points[0].x_m, points[0].y_m};
        req.priority = priority;
        req.description = "roomwise-sim workload";
        req.deadline = deadline;
        if (submission_->submit(req).ok()) created = 1;
    } else {
        std::vector<domain::Point2> ps;
        for (const auto& p : points) ps.push_back({p.x_m, p.y_m});
        if (auto t = submission_->submit_chain(ps, priority, std::nullopt,
                                               "roomwise-sim workload chain", deadline);
            t.ok()) {
            created = 1;  // a chain goes to one robot
        }
    }
    // New work wakes one idle robot per submission (api TaskService on_new_work), in the
    // order of the server's session map (robot ids).
    std::vector<Robot*> by_id;
    for (auto& r : robots_) by_id.push_back(r.get());
    std::sort(by_id.begin(), by_id.end(), [](const Robot* a, const Robot* b) { return a->id < b->id; });
    for (auto* r : by_id) {
        if (created == 0) break;
        if (r->idle) {
            // A nudge is a NoTask with retry 0: the agent asks again after its least retry
            // (200 ms of wall time).
            r->idle = false;
            r->next_request = std::min(r->next_request,
                                       after(clock_.now(), Seconds(0.2 * options_.speed)));
            --created;
        }
    }
}

void FleetSimulation::request(Robot& r, domain::Timestamp now) {
    ++counters_.requests;
    domain::TaskRequest req{r.id, r.core->battery_pct(),
                            {r.core->pose().x_m, r.core->pose().y_m, r.core->pose().yaw_rad}};
    // The store's snapshot as the decision will see it: for the decision hook, and for the
    // attempt trace's view of the door (one load for both; a request changes no door).
    std::optional<domain::AllocationSnapshot> before;
    if (hook_ || attempt_hook_) before = store_->load_snapshot();
    r.idle = false;
    auto a = dispatcher_->request_task(req);
    const Seconds least_retry{0.2 * options_.speed};  // the agent waits at least 200 ms wall
    if (!a.ok()) {
        r.next_request = after(now, std::max(least_retry, Seconds(5.0)));
        return;
    }
    r.door_seen_open.reset();
    if (attempt_hook_ && a->kind != allocator::DecisionKind::kIdle && !a->goal_doors.empty() &&
        a->goal_doors.front()) {
        for (const auto& d : before->doors) {
            if (d.door.id != *a->goal_doors.front() || !d.last_update) continue;
            r.door_seen_open = d.open;
            r.door_seen_age_s = std::chrono::duration<double>(now - *d.last_update).count();
        }
    }
    if (hook_) hook_({now, req, std::move(*before), *a});
    if (a->kind == allocator::DecisionKind::kIdle) {
        const double retry_s = std::max(static_cast<double>(a->retry_after.count()),
                                        options_.idle_retry_floor_s);
        r.next_request = after(now, std::max(least_retry, Seconds(retry_s)));
        r.idle = true;
        return;
    }
    ++counters_.assignments;
    if (a->kind == allocator::DecisionKind::kExecute) audit(*a, now, req.pose.position());
    r.incoming = assignment_for_robot(*a);
    r.incoming_ticks = options_.answer_delay_ticks;
}

void FleetSimulation::audit(const services::Assignment& a, domain::Timestamp now,
                            domain::Point2 here) {
    const auto& config = allocator_->config();
    audit_.floor = config.expected.min_attempt_p;
    const auto hold = std::chrono::duration<double>(config.expected.outlook.observation_hold_s);
    for (std::size_t i = 0; i < a.goals.size() && i < a.goal_doors.size(); ++i) {
        const auto from = i == 0 ? here : a.goals[i - 1].position;
        if (!a.goal_doors[i]) {
            ++audit_.no_door;
            continue;
        }
        const auto door = *a.goal_doors[i];
        // A robot already in the goal's room (the last goal was there) passes no door.
        const auto passed = world_.building.doors_between(from, a.goals[i].position);
        if (std::find(passed.begin(), passed.end(), door) == passed.end()) {
            ++audit_.inside_room;
            continue;
        }
        ++audit_.goals;
        const auto arrival = a.goals[i].expected_arrival;
        const double eta_s = std::chrono::duration<double>(arrival - now).count();
        const double p = lookup().possibility_around(
            door, arrival, allocator::arrival_half_width(config, eta_s));
        if (p >= audit_.floor) continue;
        const auto seen = store_->door_state(door);
        if (seen && seen->open.value_or(false) && seen->last_update &&
            now - *seen->last_update <= hold) {
            ++audit_.below_seen_open;
        } else if (i < a.tasks.size() && a.tasks[i].deadline) {
            ++audit_.below_deadline;
        } else if (a.idle_attempt && p >= config.expected.idle_min_attempt_p) {
            ++audit_.below_idle_attempt;
        } else if (i > 0 && !config.expected.floor_whole_chain && p > 0.0) {
            ++audit_.below_later_goal;
        } else {
            ++audit_.below_unexplained;
        }
    }
}

void FleetSimulation::record_outcome(Robot& r, const agent::TaskOutcome& o, domain::Timestamp now) {
    if (attempt_hook_) {
        AttemptRecord rec{r.started, now, r.id, o, {}, r.door_seen_open, r.door_seen_age_s};
        if (r.running) {
            for (const auto& g : r.running->goals) rec.goal_doors.push_back(g.door_id);
        }
        attempt_hook_(rec);
    }
    r.running.reset();
    for (std::size_t i = 0; i < o.task_ids.size(); ++i) {
        const auto co = services::chain_task_outcome(o.succeeded, o.description, o.goals_reached,
                                                     static_cast<int>(i));
        std::optional<domain::TaskOdometry> odo;
        if (i < o.task_odometry.size()) {
            const auto& leg = o.task_odometry[i];
            odo = domain::TaskOdometry{leg.distance_m, leg.energy_pct, leg.drive_s};
        }
        (void)store_->record_result(o.task_ids[i], o.attempt_token, co.outcome, co.reason, now, odo);
    }
    r.next_request = now;  // the agent asks again as soon as its result is out
}

void FleetSimulation::flush_measurements(Robot& r, domain::Timestamp now) {
    // The outbox's resend clock: simulated time on the steady clock's scale (every batch is
    // acknowledged at once here, so resends never happen).
    const auto steady = std::chrono::steady_clock::time_point(
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(now.time_since_epoch()));
    const auto due = r.core->outbox().take_due(steady);
    if (due.empty()) return;
    std::vector<services::DoorObservation> batch;
    std::vector<std::uint64_t> ids;
    for (const auto& d : due) {
        batch.push_back({r.id, d.observation.door_id, d.observation.measured_at,
                         d.observation.open, d.id});
        ids.push_back(d.id);
    }
    // Stored or rejected, every measurement of the batch is settled (common::settled_...).
    if (recorder_->ingest(batch).ok()) r.core->outbox().acknowledge(ids);
}

void FleetSimulation::run_day(int day, domain::Timestamp start) {
    const std::uint64_t day_seed = static_cast<std::uint64_t>(options_.seed) * 100 + day;
    const Seconds tick{std::max(0.05 * options_.speed, 1e-3)};        // the agents' 50 ms
    const Seconds broadcast_every{std::max(0.5 * options_.speed, 1e-3)};  // roomwise-sim 500 ms
    const Seconds report_every{std::max(1.0 * options_.speed, 1e-3)};     // station reports, 1 s
    const Seconds housekeeping_every{std::max(1.0 * options_.speed, 1e-3)};
    const auto end = after(start, Seconds(options_.day_hours * 3600.0));
    clock_.set(start);

    // The server restarts on the same state; the new agents hold nothing, so what the previous
    // day's robots held is released (api RobotLinkService::release_running).
    for (const auto& t : store_->all_tasks()) {
        if (t.status == domain::TaskStatus::kRunning) {
            (void)store_->record_result(t.id, t.attempt_token, services::TaskOutcome::kFailed,
                                        "robot reconnected without the task", start);
        }
    }
    (void)store_->requeue_expired_leases(start);

    // A fresh simulator: doors, stations (reported Free) and the workload of the day's seed.
    std::vector<sim::SimDoor> doors;
    for (const auto& d : world_.building.doors) {
        const auto* room = world_.building.room(d.room_id);
        doors.push_back({d.id, d.position, d.room_id, room != nullptr ? room->kind : ""});
    }
    sim::DoorSimulator door_sim(schedule_, doors, day_seed);
    std::map<int, sim::ChargingStation> stations;
    for (const auto& s : world_.building.stations) {
        stations.emplace(s.id, sim::ChargingStation(s.id, {options_.charge_rate_pct_per_s}));
    }
    const auto report = [this](const sim::StationSnapshot& s) {
        std::optional<domain::RobotId> robot;
        if (!s.robot_id.empty()) robot = s.robot_id;
        (void)store_->update_station_state(s.id, to_domain(s.state), robot, s.battery_pct,
                                           domain::Seconds{s.remaining_s});
    };
    for (const auto& [id, st] : stations) report(st.snapshot());
    sim::WorkloadConfig wc;
    wc.tasks_per_hour = options_.rate_per_hour;
    wc.chain_fraction = options_.chain_fraction;
    wc.deadline_fraction = options_.deadline_fraction;
    wc.deadline_min = options_.deadline_min;
    wc.seed = day_seed * 7919 + 1;
    wc.start = start;
    sim::WorkloadGenerator workload(wc, world_);
    (void)workload.due(start);

    // Fresh agents (roomwise-agent --count N): corridor start slots, full battery.
    robots_.clear();
    const auto slots = domain::corridor_points(world_, 64, 0.5, 1.5);
    for (int i = 0; i < options_.robots; ++i) {
        agent::RobotConfig rc;
        rc.robot_id = absl::StrCat("robot-", i + 1);
        rc.motion = {options_.server.robot_speed_mps, options_.server.robot_turn_rate_radps};
        rc.battery = {options_.server.battery_w_position, options_.server.battery_w_angle};
        for (const auto& d : world_.building.doors) rc.door_points[d.id] = d.position;
        const auto p = slots.empty() ? domain::Point2{world_.building.stations.front().position}
                                     : slots[static_cast<std::size_t>(i) % slots.size()];
        auto r = std::make_unique<Robot>();
        r->id = rc.robot_id;
        r->core = std::make_unique<agent::RobotCore>(rc, domain::Pose2{p.x_m, p.y_m, 0.0}, 100.0,
                                                     next_measurement_id_);
        next_measurement_id_ += 1000000000ULL;
        r->next_request = start;
        (void)env_->upsert_robot(r->id, 100.0, {p.x_m, p.y_m, 0.0}, true, start);
        robots_.push_back(std::move(r));
    }

    auto next_broadcast = start;
    auto last_report = start;
    auto next_housekeeping = start;
    for (auto now = start; now < end;) {
        // The door broadcast (its timestamp is the broadcast's simulated time).
        door_sim.advance(now);
        if (now >= next_broadcast) {
            next_broadcast = after(next_broadcast, broadcast_every);
            std::vector<agent::DoorReading> readings;
            for (const auto& s : door_sim.states()) {
                readings.push_back({s.door_id, s.position, s.open, now});
            }
            for (auto& r : robots_) r->core->set_doors(readings);
            if (is_state_oracle(options_.strategy)) {
                std::vector<services::HistoryReading> sensed;
                const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                                    now.time_since_epoch()).count();
                for (const auto& s : door_sim.states()) {
                    sensed.push_back({absl::StrCat(s.door_id, "@", ms), s.door_id, now, s.open});
                }
                (void)recorder_->report_sensor_readings("door-contacts", sensed);
            }
        }
        // Answers arriving: the robot starts the task (a refusal is its failed result).
        for (auto& r : robots_) {
            if (!r->incoming || r->incoming_ticks-- > 0) continue;
            auto task = std::move(*r->incoming);
            r->incoming.reset();
            r->running = task;
            r->started = now;
            if (auto st = r->core->assign(task, now); !st.ok()) {
                record_outcome(*r,
                               {task.task_ids, task.kind, false, std::string(st.message()),
                                task.attempt_token, 0, {}},
                               now);
            }
        }
        const auto next = std::min(after(now, tick), end);
        const Seconds dt = next - now;
        now = next;
        clock_.set(now);
        // Robots move, sense and finish; a charging task calls its station.
        for (auto& r : robots_) {
            r->core->step(dt, now);
            if (auto call = r->core->take_charge_call()) {
                auto it = stations.find(call->station_id);
                absl::Status started =
                    it == stations.end()
                        ? absl::NotFoundError(absl::StrCat("station ", call->station_id, " not found"))
                        : it->second.start(r->id, call->battery_pct, call->charge_to_pct);
                if (!started.ok()) {
                    r->core->charging_finished(false, std::string(started.message()));
                } else {
                    r->station = call->station_id;
                    report(it->second.snapshot());
                }
            }
        }
        // Stations charge; a finished charge (or one that needed none) ends the robot's stream.
        const bool report_due = now - last_report >= report_every;
        if (report_due) last_report = now;
        for (auto& r : robots_) {
            if (!r->station) continue;
            auto& st = stations.at(*r->station);
            const bool finished = st.step(dt) || st.state() == sim::StationState::kChargingFinished;
            r->core->charging_progress(st.snapshot().battery_pct);
            if (finished || report_due) report(st.snapshot());
            if (finished || !r->core->charging()) {
                if (finished) r->core->charging_finished(true, "");
                (void)st.leave(r->id);
                report(st.snapshot());
                r->station.reset();
            }
        }
        for (auto& r : robots_) {
            if (auto o = r->core->take_outcome()) record_outcome(*r, *o, now);
            flush_measurements(*r, now);
            recorder_->robot_heartbeat(r->id, r->core->battery_pct(),
                                       {r->core->pose().x_m, r->core->pose().y_m,
                                        r->core->pose().yaw_rad});
        }
        // Workload arrivals (the first call only started the process).
        for (const auto& s : workload.due(now)) submit(s.points, s.priority, s.deadline);
        // Housekeeping: leases of the robots that hold tasks are renewed (their state
        // messages), expired ones requeued, heartbeats written.
        if (now >= next_housekeeping) {
            next_housekeeping = after(now, housekeeping_every);
            for (auto& r : robots_) {
                if (r->core->busy()) {
                    (void)store_->renew_lease(r->id, now + dispatcher_->options().lease);
                }
            }
            (void)store_->requeue_expired_leases(now);
            (void)recorder_->flush_heartbeats();
        }
        // Task requests of idle robots whose retry time has come.
        for (auto& r : robots_) {
            if (r->core->busy() || r->incoming || now < r->next_request) continue;
            request(*r, now);
        }
    }
}

std::vector<eval::TaskRecord> FleetSimulation::task_records() const {
    std::vector<eval::TaskRecord> out;
    for (const auto& t : store_->all_tasks()) {
        eval::TaskRecord r;
        r.type = t.type == domain::TaskType::kCharging                ? eval::TaskRecord::Type::kCharging
                 : t.type == domain::TaskType::kGatherEnvironmentInfo ? eval::TaskRecord::Type::kGather
                                                                      : eval::TaskRecord::Type::kExecute;
        r.completed = t.status == domain::TaskStatus::kRanToCompletion;
        r.robot_id = t.robot_id.value_or("");
        r.attempts = t.attempts;
        r.created_s = unix_s(t.created_at);
        if (t.start_time) r.start_s = unix_s(*t.start_time);
        if (t.finish_time) r.finish_s = unix_s(*t.finish_time);
        if (t.deadline) r.deadline_s = unix_s(*t.deadline);
        if (t.odometry) {
            r.has_odometry = true;
            r.distance_m = t.odometry->distance_m;
            r.energy_pct = t.odometry->energy_pct;
            r.drive_s = t.odometry->drive_s;
        }
        out.push_back(std::move(r));
    }
    return out;
}

namespace {

/// The first time at or after `now` with the same weekday and time of day as `slot_start`.
domain::Timestamp next_occurrence(domain::Timestamp now, domain::Timestamp slot_start) {
    constexpr auto week = std::chrono::days(7);
    const auto offset = (slot_start - now) % week;  // in (-week, week)
    return now + (offset < domain::Timestamp::duration::zero() ? offset + week : offset);
}

}  // namespace

std::vector<eval::PossibilitySlot> FleetSimulation::possibility_slots() const {
    using namespace std::chrono;
    const auto& table = learned_ ? *learned_ : *table_;
    // 2024-01-01 was a Monday: a time in each weekday's slots.
    const sys_days monday = year{2024} / January / 1;
    const auto slot = table.config().slot_length;
    std::vector<eval::PossibilitySlot> out;
    for (const auto& d : world_.building.doors) {
        for (int w = 1; w <= 7; ++w) {
            for (int s = 0; s < table.slots_per_day(); ++s) {
                const auto at = domain::Timestamp(monday + days(w - 1)) + s * slot;
                const auto row = table.row(d.id, at);
                if (!row) continue;
                double p = row->possibility;
                // A model other than the table: its forecast for the middle of the slot's next
                // occurrence after now (the learning curve then measures the active model,
                // the way roomwise-predict-eval's --truth MAE does).
                if (predictor_ && !learned_) {
                    p = predictor_->possibility(d.id, next_occurrence(clock_.now(), at) + slot / 2);
                }
                out.push_back({d.id, w, static_cast<int>(row->slot_start.count() / 3600), p,
                               row->init_possibility, row->total});
            }
        }
    }
    return out;
}

eval::Truth FleetSimulation::truth() const {
    eval::Truth t;
    for (const auto& row : sim::ground_truth(schedule_, world_.building)) {
        t[{row.door_id, row.iso_weekday, row.hour}] = row.open_probability;
    }
    return t;
}

}  // namespace roomwise::whatif
