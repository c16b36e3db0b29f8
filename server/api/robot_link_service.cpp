#include "api/robot_link_service.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <set>

#include "absl/strings/str_cat.h"
#include "api/convert.hpp"
#include "api/robot_message_validation.hpp"
#include "api/request_validation.hpp"
#include "api/robot_factsheet_convert.hpp"
#include "services/ports/store_errors.hpp"

namespace roomwise::api {

struct RobotLinkService::Session {
    grpc::ServerReaderWriter<v1::ServerMessage, v1::RobotMessage>* stream = nullptr;
    grpc::ServerContext* ctx = nullptr;
    /// Steady time of the last message read (nanoseconds since the steady epoch).
    std::atomic<std::int64_t> last_heard_ns{0};
    std::atomic<bool> fenced{false};  ///< a newer stream of the same robot took over
    std::mutex write_mu;
    /// The robot as the services know it (read thread only); robot_id empty until Hello.
    services::RobotSession state;
    std::weak_ptr<Session> self;
    bool closed = false;  ///< guarded by write_mu; the stream is gone once Connect returns
    std::atomic<bool> idle{false};  ///< the last answer to a task request was NoTask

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

bool valid_battery(double b) { return std::isfinite(b) && b >= 0.0 && b <= 100.0; }
bool valid_pose(const v1::Pose& p) {
    return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.yaw()) &&
           std::abs(p.x()) < 1e6 && std::abs(p.y()) < 1e6;
}
domain::Pose2 from_proto_pose(const v1::Pose& p) { return {p.x(), p.y(), p.yaw()}; }

/// The battery (percent) when it is one.
std::optional<double> battery_of(double b) {
    return valid_battery(b) ? std::optional(b) : std::nullopt;
}
/// The pose when the message has a usable one.
std::optional<domain::Pose2> pose_of(bool has, const v1::Pose& p) {
    return has && valid_pose(p) ? std::optional(from_proto_pose(p)) : std::nullopt;
}

/// The result's odometry for its i-th task; nullopt when the robot sent none or nonsense.
std::optional<domain::TaskOdometry> task_odometry(const v1::TaskResult& r, int i) {
    if (i >= r.task_odometry_size()) return std::nullopt;
    const auto& o = r.task_odometry(i);
    const auto ok = [](double v) { return std::isfinite(v) && v >= 0.0; };
    if (!ok(o.distance_m()) || !ok(o.energy_pct()) || !ok(o.drive_seconds())) return std::nullopt;
    return domain::TaskOdometry{o.distance_m(), o.energy_pct(), o.drive_seconds()};
}

services::RobotResult from_proto(const v1::TaskResult& r) {
    services::RobotResult out;
    out.task_ids.assign(r.task_ids().begin(), r.task_ids().end());
    out.attempt_token = r.attempt_token();
    out.succeeded = r.succeeded();
    out.goals_reached = r.goals_reached();
    out.description = r.description();
    for (int i = 0; i < r.task_ids_size(); ++i) out.odometry.push_back(task_odometry(r, i));
    return out;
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

RobotLinkService::RobotLinkService(services::RobotSessions& sessions,
                                   services::FleetEvents& events,
                                   std::function<v1::ClockInfo()> clock_info, Options options)
    : sessions_(sessions), events_(events), clock_info_(std::move(clock_info)),
      options_(std::move(options)) {}

std::size_t RobotLinkService::connected() const {
    std::lock_guard lock(mu_);
    return streams_by_robot_.size();
}

bool RobotLinkService::notify_cancel(const domain::RobotId& robot,
                                     const std::vector<domain::TaskId>& task_ids,
                                     const std::string& reason) {
    std::shared_ptr<Session> s;
    {
        std::lock_guard lock(mu_);
        auto it = streams_by_robot_.find(robot);
        if (it == streams_by_robot_.end()) return false;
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
        session->last_heard_ns = options_.steady().time_since_epoch().count();
        if (session->fenced) {
            result = {grpc::StatusCode::ABORTED,
                      "a newer stream of robot '" + session->state.robot_id + "' took over this one"};
            break;
        }
        if (session->state.robot_id.empty() && !msg.has_hello()) {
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
            const auto st = services::status_from_current_exception();
            spdlog::warn("robot {}: {}", session->state.robot_id, std::string(st.message()));
            v1::ServerMessage m;
            m.mutable_ack()->set_seq(msg.seq());
            m.mutable_ack()->set_ok(false);
            m.mutable_ack()->set_error(std::string(st.message()));
            session->write(m);
        }
    }
    if (!session->state.robot_id.empty()) {
        bool current = false;
        {
            std::lock_guard lock(mu_);
            auto it = streams_by_robot_.find(session->state.robot_id);
            if (it != streams_by_robot_.end() && it->second == session) {
                streams_by_robot_.erase(it);
                current = true;
            }
        }
        if (current) {  // a fenced stream's robot is connected on its newer stream
            sessions_.disconnected(session->state);
            spdlog::info("robot {} disconnected", session->state.robot_id);
        }
    }
    session->close();
    streams_.fetch_sub(1);
    return result;
}

void RobotLinkService::handle(Session& s, const v1::RobotMessage& msg) {
    absl::Status outcome;  // what the Ack says
    switch (msg.body_case()) {
        case v1::RobotMessage::kHello: outcome = on_hello(s, msg.hello()); break;
        case v1::RobotMessage::kTaskRequest: on_task_request(s, msg.seq(), msg.task_request()); break;
        case v1::RobotMessage::kFeedback: on_feedback(s, msg.seq(), msg.feedback()); return;
        case v1::RobotMessage::kResult: on_result(s, msg.result()); break;
        case v1::RobotMessage::kState: on_state(s, msg.state()); break;
        case v1::RobotMessage::kFactsheet: outcome = on_factsheet(s, msg.factsheet()); break;
        default: break;
    }
    v1::ServerMessage ack;
    ack.mutable_ack()->set_seq(msg.seq());
    ack.mutable_ack()->set_ok(outcome.ok());
    if (!outcome.ok()) ack.mutable_ack()->set_error(std::string(outcome.message()));
    s.write(ack);
}

grpc::Status RobotLinkService::claim_identity(Session& s, const domain::RobotId& robot_id) {
    if (!s.state.robot_id.empty() && s.state.robot_id != robot_id) {
        return {grpc::StatusCode::FAILED_PRECONDITION,
                absl::StrCat("this stream is robot '", s.state.robot_id, "'; a second Hello may not say '",
                             robot_id, "'")};
    }
    std::shared_ptr<Session> old;
    {
        std::lock_guard lock(mu_);
        auto& slot = streams_by_robot_[robot_id];
        if (slot && slot.get() != &s) {
            const auto quiet = options_.steady().time_since_epoch() -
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
    s.state.robot_id = robot_id;
    return grpc::Status::OK;
}

absl::Status RobotLinkService::on_hello(Session& s, const v1::Hello& hello) {
    services::RobotSessions::observed(s.state, battery_of(hello.battery()),
                                      pose_of(true, hello.pose()));
    const std::set<domain::TaskId> robot_holds(hello.held_task_ids().begin(),
                                               hello.held_task_ids().end());
    v1::ServerMessage m;
    auto* w = m.mutable_welcome();
    w->set_robot_id(s.state.robot_id);
    for (auto id : sessions_.hello(s.state, robot_holds)) w->add_held_task_ids(id);
    *w->mutable_clock() = clock_info_();
    w->set_lease_seconds(sessions_.options().lease_seconds);
    s.write(m);
    sessions_.welcomed(s.state);
    spdlog::info("robot {} connected (battery {:.1f}%, holds {} task(s))", s.state.robot_id,
                 s.state.battery_pct, w->held_task_ids_size());
    // Last: a store that throws here leaves the robot welcomed, and the Ack says so.
    return hello.has_factsheet() ? on_factsheet(s, hello.factsheet()) : absl::OkStatus();
}

absl::Status RobotLinkService::on_factsheet(Session& s, const v1::RobotFactsheet& factsheet) {
    auto st = sessions_.factsheet(s.state, factsheet_from_proto(factsheet));
    if (!st.ok()) {
        spdlog::warn("robot {}: factsheet not stored: {}", s.state.robot_id,
                     std::string(st.message()));
        return absl::Status(st.code(), absl::StrCat("factsheet not stored: ", st.message()));
    }
    return st;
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
    s.idle = false;
    const auto started = options_.steady();
    absl::StatusOr<services::TaskAnswer> answer;
    try {
        answer = sessions_.request_task(s.state, req.battery(), from_proto_pose(req.pose()));
    } catch (...) {
        answer = services::status_from_current_exception();
    }
    const bool failed = !answer.ok();
    if (failed) {
        spdlog::warn("task request of robot {}: {}", s.state.robot_id,
                     std::string(answer.status().message()));
        answer = services::no_task_after(answer.status());
    }
    if (const auto& a = answer->assignment) {
        fill_goal(*a, m.mutable_goal());
        m.mutable_goal()->set_reply_to_seq(seq);
        spdlog::info("robot {} <- {} task(s) {} ({})", s.state.robot_id, a->tasks.size(),
                     a->tasks.empty() ? 0 : a->tasks.front().id, a->explanation);
    } else {
        auto* n = m.mutable_no_task();
        n->set_reason(answer->reason);
        n->set_retry_after_seconds(answer->retry_after_s);
        n->set_reply_to_seq(seq);
        s.idle = !failed;  // idle, not failed: nudge_idle may tell it to ask again sooner
    }
    latency_.record(options_.steady() - started);
    s.write(m);
}
std::size_t RobotLinkService::nudge_idle(std::size_t n) {
    std::vector<std::shared_ptr<Session>> idle;
    {
        std::lock_guard lock(mu_);
        for (const auto& [id, s] : streams_by_robot_) {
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
        o.robot_id = s.state.robot_id;  // the stream's identity, not what the message claims
        o.door_id = meas.door_id();
        o.measured_at = from_proto(meas.measured_at());
        o.open = meas.open();
        o.measurement_id = meas.measurement_id();
        batch.push_back(o);
    }
    services::RobotSessions::observed(s.state, battery_of(fb.battery()),
                                      pose_of(fb.has_pose(), fb.pose()));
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
        spdlog::warn("robot {}: {}", s.state.robot_id, ack->error());
    }
    ack->set_ok(true);
    sessions_.renew(s.state);
    s.write(m);
}

void RobotLinkService::on_result(Session& s, const v1::TaskResult& result) {
    services::RobotSessions::observed(s.state, battery_of(result.battery()),
                                      pose_of(result.has_pose(), result.pose()));
    sessions_.result(s.state, from_proto(result));
}

void RobotLinkService::on_state(Session& s, const v1::RobotState& state) {
    services::RobotSessions::observed(s.state, battery_of(state.battery()),
                                      pose_of(true, state.pose()));
    sessions_.state(s.state, state.current_task_id() != 0
                                 ? std::optional<domain::TaskId>(state.current_task_id())
                                 : std::nullopt);
}

}  // namespace roomwise::api
