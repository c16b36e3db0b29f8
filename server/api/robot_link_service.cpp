#include "api/robot_link_service.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <set>

#include "absl/strings/str_cat.h"
#include "api/convert.hpp"
#include "api/robot_message_validation.hpp"
#include "api/request_validation.hpp"
#include "api/task_service.hpp"
#include "db/errors.hpp"

namespace roomwise::api {

struct RobotLinkService::Session {
    grpc::ServerReaderWriter<v1::ServerMessage, v1::RobotMessage>* stream = nullptr;
    grpc::ServerContext* ctx = nullptr;
    /// Steady time of the last message read (nanoseconds since the steady epoch).
    std::atomic<std::int64_t> last_heard_ns{0};
    std::atomic<bool> fenced{false};  ///< a newer stream of the same robot took over
    std::mutex write_mu;
    domain::RobotId robot_id;  ///< empty until Hello
    double battery = 100.0;
    domain::Pose2 pose;
    std::optional<domain::TaskId> current_task;
    std::weak_ptr<Session> self;
    /// Results the robot sent that could not be stored yet (read thread only), oldest first.
    std::deque<v1::TaskResult> unrecorded_results;
    bool closed = false;  ///< guarded by write_mu; the stream is gone once Connect returns
    std::atomic<bool> idle{false};  ///< the last answer to a task request was NoTask
    /// Wall time of the last lease renewal (read thread only).
    std::optional<std::chrono::steady_clock::time_point> last_renew;

    bool write(const v1::ServerMessage& m) {
        std::lock_guard lock(write_mu);
        return !closed && stream->Write(m);
    }
    void close() {
        std::lock_guard lock(write_mu);
        closed = true;
    }
    /// Ends the stream from another thread. `ctx` lives until Connect returns, which closes
    /// the session first, so it is only touched while the session is open.
    void fence() {
        std::lock_guard lock(write_mu);
        if (closed) return;
        closed = true;
        ctx->TryCancel();
    }
};

namespace {

/// Results kept per stream while the database is away (a robot sends one per task).
constexpr std::size_t kMaxUnrecordedResults = 16;

bool valid_battery(double b) { return std::isfinite(b) && b >= 0.0 && b <= 100.0; }
bool valid_pose(const v1::Pose& p) {
    return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.yaw()) &&
           std::abs(p.x()) < 1e6 && std::abs(p.y()) < 1e6;
}
domain::Pose2 from_proto_pose(const v1::Pose& p) { return {p.x(), p.y(), p.yaw()}; }

/// The result's odometry for its i-th task; nullopt when the robot sent none or nonsense.
std::optional<domain::TaskOdometry> task_odometry(const v1::TaskResult& r, int i) {
    if (i >= r.task_odometry_size()) return std::nullopt;
    const auto& o = r.task_odometry(i);
    const auto ok = [](double v) { return std::isfinite(v) && v >= 0.0; };
    if (!ok(o.distance_m()) || !ok(o.energy_pct()) || !ok(o.drive_seconds())) return std::nullopt;
    return domain::TaskOdometry{o.distance_m(), o.energy_pct(), o.drive_seconds()};
}

void fill_goal(const services::Assignment& a, v1::TaskGoal* g) {
    for (const auto& t : a.tasks) {
        g->add_task_ids(t.id);
        g->add_target_ids(t.target_id);
    }
    g->set_type(a.tasks.empty() ? v1::TASK_TYPE_UNSPECIFIED : to_proto(a.tasks.front().type));
    for (std::size_t i = 0; i < a.goals.size(); ++i) {
        const auto& goal = a.goals[i];
        auto* out = g->add_goals();
        out->set_task_id(goal.task_id.value_or(0));
        out->set_target_id(goal.target_id);
        out->mutable_point()->set_x(goal.position.x_m);
        out->mutable_point()->set_y(goal.position.y_m);
        to_proto(goal.expected_arrival, out->mutable_expected_arrival());
        if (i < a.goal_doors.size() && a.goal_doors[i]) out->set_door_id(*a.goal_doors[i]);
    }
    for (const auto& w : a.path) {
        auto* wp = g->add_path();
        wp->set_x(w.position.x_m);
        wp->set_y(w.position.y_m);
        wp->set_qz(w.orientation.z);
        wp->set_qw(w.orientation.w);
    }
    g->set_attempt_token(a.attempt_token);
    g->set_cost(a.cost);
    g->set_explanation(a.explanation);
    if (a.station) g->set_station_id(*a.station);
    if (a.door) g->set_door_id(*a.door);
    g->set_charge_to(a.charge_to_pct);
}

}  // namespace

RobotLinkService::RobotLinkService(services::Dispatcher& dispatcher, db::TaskRepository& tasks,
                                   services::FleetEvents& events, const domain::Clock& clock,
                                   std::function<v1::ClockInfo()> clock_info, Options options)
    : dispatcher_(dispatcher), tasks_(tasks), events_(events), clock_(clock),
      clock_info_(std::move(clock_info)), options_(options) {}

std::size_t RobotLinkService::connected() const {
    std::lock_guard lock(mu_);
    return sessions_.size();
}

bool RobotLinkService::notify_cancel(const domain::RobotId& robot,
                                     const std::vector<domain::TaskId>& task_ids,
                                     const std::string& reason) {
    std::shared_ptr<Session> s;
    {
        std::lock_guard lock(mu_);
        auto it = sessions_.find(robot);
        if (it == sessions_.end()) return false;
        s = it->second;
    }
    v1::ServerMessage m;
    auto* c = m.mutable_cancel();
    for (auto id : task_ids) c->add_task_ids(id);
    c->set_reason(reason);
    return s->write(m);
}

grpc::Status RobotLinkService::Connect(
    grpc::ServerContext* ctx, grpc::ServerReaderWriter<v1::ServerMessage, v1::RobotMessage>* stream) {
    if (streams_.fetch_add(1) >= options_.max_streams) {
        streams_.fetch_sub(1);
        return {grpc::StatusCode::RESOURCE_EXHAUSTED,
                absl::StrCat("too many robot streams (limit ", options_.max_streams, ")")};
    }
    auto session = std::make_shared<Session>();
    session->stream = stream;
    session->ctx = ctx;
    session->self = session;
    v1::RobotMessage msg;
    grpc::Status result = grpc::Status::OK;
    while (!ctx->IsCancelled() && stream->Read(&msg)) {
        session->last_heard_ns = domain::steady_now().time_since_epoch().count();
        if (session->fenced) {
            result = {grpc::StatusCode::ABORTED,
                      "a newer stream of robot '" + session->robot_id + "' took over this one"};
            break;
        }
        if (session->robot_id.empty() && !msg.has_hello()) {
            result = {grpc::StatusCode::FAILED_PRECONDITION,
                      "the first message on a robot stream must be Hello"};
            break;
        }
        if (auto st = validate_robot_message(msg); !st.ok()) {
            if (msg.has_hello()) {
                result = to_grpc(st);
                break;
            }
            for (const auto& reply : rejection_replies(msg, st)) session->write(reply);
            continue;
        }
        if (msg.has_hello() && options_.check_robot_id) {
            // The identity comes from the credentials (certificate or token), not the message.
            if (auto st = options_.check_robot_id(*ctx, msg.hello().robot_id()); !st.ok()) {
                spdlog::warn("robot stream refused: {}", st.error_message());
                result = st;
                break;
            }
        }
        if (msg.has_hello()) {
            if (auto st = claim_identity(*session, msg.hello().robot_id()); !st.ok()) {
                spdlog::warn("robot stream refused: {}", st.error_message());
                result = st;
                break;
            }
        }
        try {
            handle(*session, msg);
        } catch (...) {
            const auto st = db::status_from_current_exception();
            spdlog::warn("robot {}: {}", session->robot_id, std::string(st.message()));
            v1::ServerMessage m;
            m.mutable_ack()->set_seq(msg.seq());
            m.mutable_ack()->set_ok(false);
            m.mutable_ack()->set_error(std::string(st.message()));
            session->write(m);
        }
    }
    if (!session->robot_id.empty()) {
        bool current = false;
        {
            std::lock_guard lock(mu_);
            auto it = sessions_.find(session->robot_id);
            if (it != sessions_.end() && it->second == session) {
                sessions_.erase(it);
                current = true;
            }
        }
        if (current) {  // a fenced stream's robot is connected on its newer stream
            try {
                record_presence(*session, false, session->current_task, /*force=*/true);
            } catch (...) {
                // The database may be the reason the stream ended; the lease covers the rest.
            }
            spdlog::info("robot {} disconnected", session->robot_id);
        }
    }
    session->close();
    streams_.fetch_sub(1);
    return result;
}

void RobotLinkService::handle(Session& s, const v1::RobotMessage& msg) {
    switch (msg.body_case()) {
        case v1::RobotMessage::kHello: on_hello(s, msg.hello()); break;
        case v1::RobotMessage::kTaskRequest: on_task_request(s, msg.seq(), msg.task_request()); break;
        case v1::RobotMessage::kFeedback: on_feedback(s, msg.seq(), msg.feedback()); return;
        case v1::RobotMessage::kResult: on_result(s, msg.result()); break;
        case v1::RobotMessage::kState: on_state(s, msg.state()); break;
        default: break;
    }
    v1::ServerMessage ack;
    ack.mutable_ack()->set_seq(msg.seq());
    ack.mutable_ack()->set_ok(true);
    s.write(ack);
}

grpc::Status RobotLinkService::claim_identity(Session& s, const domain::RobotId& robot_id) {
    if (!s.robot_id.empty() && s.robot_id != robot_id) {
        return {grpc::StatusCode::FAILED_PRECONDITION,
                absl::StrCat("this stream is robot '", s.robot_id, "'; a second Hello may not say '",
                             robot_id, "'")};
    }
    std::shared_ptr<Session> old;
    {
        std::lock_guard lock(mu_);
        auto& slot = sessions_[robot_id];
        if (slot && slot.get() != &s) {
            const auto quiet = domain::steady_now().time_since_epoch() -
                               std::chrono::steady_clock::duration(slot->last_heard_ns.load());
            if (quiet < options_.takeover_after_quiet) {
                return {grpc::StatusCode::ALREADY_EXISTS,
                        absl::StrCat("robot '", robot_id, "' is already connected on a live stream (",
                                     "last message ",
                                     std::chrono::duration_cast<std::chrono::milliseconds>(quiet).count(),
                                     " ms ago); a second stream is accepted once the first has been "
                                     "quiet for ", options_.takeover_after_quiet.count(), " ms")};
            }
            old = slot;
            old->fenced = true;
        }
        slot = s.self.lock();
    }
    if (old) {
        // Its read loop ends on the cancel; its tasks are settled by this stream's Hello.
        spdlog::warn("robot {}: a new stream takes over from one quiet for at least {} ms (fenced)",
                     robot_id, options_.takeover_after_quiet.count());
        old->fence();
    }
    s.robot_id = robot_id;
    return grpc::Status::OK;
}

void RobotLinkService::on_hello(Session& s, const v1::Hello& hello) {
    if (valid_battery(hello.battery())) s.battery = hello.battery();
    if (valid_pose(hello.pose())) s.pose = from_proto_pose(hello.pose());

    // The server's word on what this robot holds: its Running tasks. Tasks the robot no longer
    // holds (it restarted) go back to the queue; tasks it holds that the server gave to someone
    // else are not listed, so the robot drops them.
    std::set<domain::TaskId> robot_holds(hello.held_task_ids().begin(), hello.held_task_ids().end());
    v1::ServerMessage m;
    auto* w = m.mutable_welcome();
    w->set_robot_id(s.robot_id);
    for (auto id : release_running(s.robot_id, robot_holds, "robot reconnected without the task")) {
        w->add_held_task_ids(id);
    }
    *w->mutable_clock() = clock_info_();
    w->set_lease_seconds(options_.lease_seconds);
    s.write(m);
    renew(s, /*force=*/true);
    record_presence(s, true, std::nullopt, /*force=*/true);
    spdlog::info("robot {} connected (battery {:.1f}%, holds {} task(s))", s.robot_id, s.battery,
                 w->held_task_ids_size());
}

void RobotLinkService::on_task_request(Session& s, std::uint64_t seq, const v1::TaskRequest& req) {
    v1::ServerMessage m;
    if (!valid_battery(req.battery()) || !valid_pose(req.pose())) {
        auto* n = m.mutable_no_task();
        n->set_reason(absl::StrCat("invalid task request: battery must be 0..100 and the pose finite (battery ",
                                   req.battery(), ")"));
        n->set_retry_after_seconds(5);
        n->set_reply_to_seq(seq);
        s.write(m);
        return;
    }
    s.battery = req.battery();
    s.pose = from_proto_pose(req.pose());
    s.idle = false;
    domain::TaskRequest r{s.robot_id, req.battery(), s.pose};
    const auto started = domain::steady_now();
    absl::StatusOr<services::Assignment> a;
    try {
        retry_unrecorded_results(s, true);  // the robot no longer holds those tasks
        a = dispatcher_.request_task(r);
    } catch (...) {
        a = db::status_from_current_exception();
    }
    if (!a.ok()) {
        auto* n = m.mutable_no_task();
        n->set_reason(std::string(a.status().message()));
        n->set_retry_after_seconds(absl::IsUnavailable(a.status()) ? 2 : 5);
        spdlog::warn("task request of robot {}: {}", s.robot_id, std::string(a.status().message()));
    } else if (a->kind == allocator::DecisionKind::kIdle) {
        auto* n = m.mutable_no_task();
        n->set_reason(a->explanation);
        n->set_retry_after_seconds(std::max(static_cast<double>(a->retry_after.count()),
                                            options_.idle_retry_floor_wall_s * clock_.speed()));
        s.idle = true;
    } else {
        fill_goal(*a, m.mutable_goal());
        s.current_task = a->tasks.empty() ? std::nullopt : std::optional(a->tasks.front().id);
        spdlog::info("robot {} <- {} task(s) {} ({})", s.robot_id, a->tasks.size(),
                     a->tasks.empty() ? 0 : a->tasks.front().id, a->explanation);
    }
    if (m.has_goal()) {
        m.mutable_goal()->set_reply_to_seq(seq);
    } else {
        m.mutable_no_task()->set_reply_to_seq(seq);
    }
    latency_.record(domain::steady_now() - started);
    s.write(m);
}

std::size_t RobotLinkService::nudge_idle(std::size_t n) {
    std::vector<std::shared_ptr<Session>> idle;
    {
        std::lock_guard lock(mu_);
        for (const auto& [id, s] : sessions_) {
            if (idle.size() >= n) break;
            if (s->idle.load()) idle.push_back(s);
        }
    }
    v1::ServerMessage m;
    m.mutable_no_task()->set_reason("new work: ask again");
    m.mutable_no_task()->set_retry_after_seconds(0);
    std::size_t told = 0;
    for (const auto& s : idle) {
        // Only robots still idle: one that asked meanwhile gets its answer instead.
        if (s->idle.exchange(false) && s->write(m)) ++told;
    }
    return told;
}

void RobotLinkService::on_feedback(Session& s, std::uint64_t seq, const v1::TaskFeedback& fb) {
    std::vector<services::DoorObservation> batch;
    v1::ServerMessage m;
    auto* ack = m.mutable_ack();
    ack->set_seq(seq);
    for (int i = 0; i < fb.measurements_size(); ++i) {
        const auto& meas = fb.measurements(i);
        if (auto st = validate_timestamp(meas.measured_at(),
                                         absl::StrCat("feedback.measurements[", i, "].measured_at"));
            !st.ok()) {
            auto* r = ack->add_rejected_measurements();
            r->set_measurement_id(meas.measurement_id());
            r->set_reason(std::string(services::to_string(services::MeasurementRejection::kBadTime)));
            r->set_message(std::string(st.message()));
            events_.count_rejected(services::MeasurementRejection::kBadTime);
            continue;
        }
        services::DoorObservation o;
        o.robot_id = s.robot_id;  // the stream's identity, not what the message claims
        o.door_id = meas.door_id();
        o.measured_at = from_proto(meas.measured_at());
        o.open = meas.open();
        o.measurement_id = meas.measurement_id();
        batch.push_back(o);
    }
    if (valid_battery(fb.battery())) s.battery = fb.battery();
    if (fb.has_pose() && valid_pose(fb.pose())) s.pose = from_proto_pose(fb.pose());
    if (!batch.empty()) {
        auto outcome = events_.ingest(batch);
        if (!outcome.ok()) {
            ack->set_ok(false);
            ack->set_error(std::string(outcome.status().message()));
            s.write(m);
            return;
        }
        std::set<std::uint64_t> refused;
        for (const auto& r : outcome->rejected) {
            refused.insert(r.measurement_id);
            auto* out = ack->add_rejected_measurements();
            out->set_measurement_id(r.measurement_id);
            out->set_reason(std::string(services::to_string(r.reason)));
            out->set_message(r.message);
        }
        for (const auto& o : batch) {
            if (!refused.contains(o.measurement_id)) ack->add_measurement_ids(o.measurement_id);
        }
    }
    if (ack->rejected_measurements_size() > 0) {
        const auto& first = ack->rejected_measurements(0);
        ack->set_error(absl::StrCat(ack->rejected_measurements_size(), " of ",
                                    fb.measurements_size(), " measurements rejected; the first: ",
                                    first.message()));
        spdlog::warn("robot {}: {}", s.robot_id, ack->error());
    }
    ack->set_ok(true);
    renew(s);
    s.write(m);
}

void RobotLinkService::on_result(Session& s, const v1::TaskResult& result) {
    if (valid_battery(result.battery())) s.battery = result.battery();
    if (result.has_pose() && valid_pose(result.pose())) s.pose = from_proto_pose(result.pose());
    // The robot forgets a result once the server acks it, even with ok = false, so a result
    // that cannot be stored now (database away) is kept here and applied again later. Without
    // this its task stayed Running for ever, the lease renewed by the robot's own state
    // messages while the robot did other work (tests/integration/faults/db_outage.sh).
    // A robot resends a result the server could not store (ack ok = false); keep it once.
    const bool kept = std::any_of(
        s.unrecorded_results.begin(), s.unrecorded_results.end(),
        [&](const v1::TaskResult& r) { return r.attempt_token() == result.attempt_token(); });
    if (!kept && s.unrecorded_results.size() >= kMaxUnrecordedResults) {
        s.unrecorded_results.pop_front();  // the lease releases that task in the end
    }
    if (!kept) s.unrecorded_results.push_back(result);
    retry_unrecorded_results(s, false);
    s.current_task.reset();
    record_presence(s, true, std::nullopt);
}

void RobotLinkService::retry_unrecorded_results(Session& s, bool late) {
    while (!s.unrecorded_results.empty()) {
        const auto& r = s.unrecorded_results.front();
        apply_result(s, r);  // throws while the database is away
        if (late) {
            spdlog::info("robot {}: result for task {} (token {}) stored on a retry", s.robot_id,
                         r.task_ids_size() > 0 ? r.task_ids(0) : 0, r.attempt_token());
        }
        s.unrecorded_results.pop_front();
    }
}

void RobotLinkService::apply_result(Session& s, const v1::TaskResult& result) {
    const auto now = clock_.now();
    const int reached = result.goals_reached();
    for (int i = 0; i < result.task_ids_size(); ++i) {
        const auto id = result.task_ids(i);
        if (auto owner = check_result_owner(tasks_, id, s.robot_id); !owner.ok()) {
            spdlog::warn("robot {}: result for task {} ignored: {}", s.robot_id, id,
                         std::string(owner.message()));
            continue;
        }
        db::TaskOutcome outcome = db::TaskOutcome::kSucceeded;
        std::string reason = result.description();
        if (!result.succeeded()) {
            if (i < reached) {
                outcome = db::TaskOutcome::kSucceeded;  // reached before the chain failed
            } else if (reason == "canceled") {
                // The robot stopped its assignment because the server canceled a task of it. The
                // canceled ones have a new token (this result is stale for them); one still
                // Running was not canceled: it goes back to the queue, not to Canceled.
                outcome = db::TaskOutcome::kFailed;
                reason = "not attempted: the robot's assignment was stopped by a cancel";
            } else {
                outcome = db::TaskOutcome::kFailed;
                if (i > reached) reason = absl::StrCat("not attempted: an earlier goal failed (", reason, ")");
            }
        }
        auto r = tasks_.record_result(id, result.attempt_token(), outcome, reason, now,
                                      task_odometry(result, i));
        if (!r.ok()) {
            spdlog::info("robot {}: result for task {} not applied: {}", s.robot_id, id,
                         std::string(r.status().message()));
        }
    }
}

void RobotLinkService::on_state(Session& s, const v1::RobotState& state) {
    if (valid_battery(state.battery())) s.battery = state.battery();
    if (valid_pose(state.pose())) s.pose = from_proto_pose(state.pose());
    if (state.current_task_id() != 0) s.current_task = state.current_task_id();
    renew(s);
    retry_unrecorded_results(s, true);
    record_presence(s, true,
                    state.current_task_id() ? std::optional(state.current_task_id())
                                            : std::nullopt);
}

std::vector<domain::TaskId> RobotLinkService::release_running(const domain::RobotId& robot,
                                                             const std::set<domain::TaskId>& keep,
                                                             const std::string& reason) {
    db::TaskFilter f;
    f.status = domain::TaskStatus::kRunning;
    f.robot_id = robot;
    std::vector<domain::TaskId> kept;
    std::vector<domain::Task> release;
    std::string token;
    do {
        auto page = tasks_.list(f, db::TaskRepository::kMaxPageSize, token);
        if (!page.ok()) break;
        for (const auto& t : page->tasks) {
            if (keep.contains(t.id)) {
                kept.push_back(t.id);
            } else {
                release.push_back(t);
            }
        }
        token = page->next_page_token;
    } while (!token.empty());
    // After the walk: releasing changes the rows the keyset pages over.
    for (const auto& t : release) {
        auto r = tasks_.record_result(t.id, t.attempt_token, db::TaskOutcome::kFailed, reason,
                                      clock_.now());
        if (r.ok()) spdlog::info("robot {}: task {} released ({})", robot, t.id, reason);
    }
    return kept;
}

void RobotLinkService::renew(Session& s, bool force) {
    if (!force && !s.current_task) return;  // nothing held, nothing to renew
    const auto now = domain::steady_now();
    const double lease_wall_s = options_.lease_seconds / std::max(clock_.speed(), 1e-9);
    if (!force && s.last_renew &&
        std::chrono::duration<double>(now - *s.last_renew).count() < lease_wall_s / 4.0) {
        return;
    }
    const auto until = clock_.now() + std::chrono::duration_cast<domain::Duration>(
                                          std::chrono::duration<double>(options_.lease_seconds));
    (void)tasks_.renew_lease(s.robot_id, until);
    s.last_renew = now;
}

void RobotLinkService::record_presence(Session& s, bool connected,
                                       std::optional<domain::TaskId> task, bool force) {
    if (force || !connected) {
        (void)events_.robot_seen(s.robot_id, s.battery, s.pose, connected, task);
    } else {
        events_.robot_heartbeat(s.robot_id, s.battery, s.pose);  // batched, ~1 s
    }
}

}  // namespace roomwise::api
