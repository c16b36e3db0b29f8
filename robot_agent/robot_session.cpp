#include "robot_agent/robot_session.hpp"

#include <grpcpp/grpcpp.h>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <random>
#include <thread>

#include "common/backoff.hpp"
#include "domain/clock.hpp"
#include "common/proto_convert.hpp"
#include "robot_agent/task_proto.hpp"
#include "robot_agent/task_retry.hpp"
#include "common/shutdown.hpp"
#include "roomwise/v1/robot_link.grpc.pb.h"
#include "roomwise/v1/simulation.grpc.pb.h"
#include "spdlog/spdlog.h"

namespace roomwise::agent {
namespace {

namespace v1 = roomwise::v1;
using Steady = std::chrono::steady_clock;

constexpr std::size_t kMaxMeasurementsPerFeedback = 200;
/// Wall time between two sends of a result the server could not store, and how often it is
/// sent at most (10 minutes: longer, the task's lease has released it anyway).
constexpr std::chrono::milliseconds kResultResendDelay{1000};
constexpr int kMaxResultResends = 600;

// Cancels a blocked call from another thread.
class CancelSlot {
public:
    void set(grpc::ClientContext* ctx) {
        std::lock_guard lock(mu_);
        ctx_ = ctx;
    }
    void cancel() {
        std::lock_guard lock(mu_);
        if (ctx_ != nullptr) ctx_->TryCancel();
    }

private:
    std::mutex mu_;
    grpc::ClientContext* ctx_ = nullptr;
};

}  // namespace

absl::StatusOr<std::shared_ptr<grpc::Channel>> make_robot_channel(
    const std::string& address, bool own_connection, const common::ServerConnection& connection) {
    grpc::ChannelArguments args;
    args.SetInt(GRPC_ARG_KEEPALIVE_TIME_MS, 20000);
    args.SetInt(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, 10000);
    args.SetInt(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 1);
    args.SetInt(GRPC_ARG_HTTP2_MAX_PINGS_WITHOUT_DATA, 0);
    args.SetInt(GRPC_ARG_INITIAL_RECONNECT_BACKOFF_MS, 200);
    args.SetInt(GRPC_ARG_MIN_RECONNECT_BACKOFF_MS, 200);
    args.SetInt(GRPC_ARG_MAX_RECONNECT_BACKOFF_MS, 5000);
    if (own_connection) args.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);
    return common::make_server_channel(address, connection, args);
}

class RobotSession::Impl {
public:
    Impl(SessionConfig session, RobotConfig robot, domain::Pose2 start, double battery_pct,
         std::shared_ptr<grpc::Channel> server, std::shared_ptr<grpc::Channel> sim)
        : session_(session),
          robot_id_(robot.robot_id),
          core_(std::move(robot), start, battery_pct, first_measurement_id()),
          link_stub_(v1::RobotLink::NewStub(server)),
          doors_stub_(v1::DoorSensors::NewStub(sim)),
          charge_stub_(v1::ChargingStations::NewStub(sim)),
          backoff_(session.backoff_initial, session.backoff_max,
                   static_cast<unsigned>(std::hash<std::string>{}(robot_id_))) {}

    void run() {
        std::thread doors([this] { door_loop(); });
        last_sim_now_ = clock_.now();
        auto next_tick = domain::steady_now();
        while (!common::Shutdown::requested()) {
            if (!stream_ && domain::steady_now() >= next_connect_) connect();
            tick();
            next_tick += session_.tick;
            const auto now = domain::steady_now();
            if (next_tick < now) next_tick = now;
            common::Shutdown::wait_for(std::chrono::duration_cast<std::chrono::milliseconds>(next_tick - now));
        }
        spdlog::info("{}: stopping", robot_id_);
        disconnect("shutdown");
        doors_cancel_.cancel();
        stop_charging();
        doors.join();
    }

private:
    static uint64_t first_measurement_id() {
        // Microseconds of wall time: ids stay unique per robot across agent restarts.
        return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                         domain::wall_now().time_since_epoch())
                                         .count());
    }

    // ---- RobotLink stream ----

    void connect() {
        ctx_ = std::make_unique<grpc::ClientContext>();
        stream_ = link_stub_->Connect(ctx_.get());
        seq_ = 0;
        welcomed_ = false;
        connect_started_ = domain::steady_now();
        reader_done_ = false;
        v1::RobotMessage hello_msg;
        auto* hello = hello_msg.mutable_hello();
        hello->set_robot_id(robot_id_);
        {
            std::lock_guard lock(core_mu_);
            hello->set_battery(core_.battery_pct());
            *hello->mutable_pose() = common::to_proto(core_.pose());
            for (auto id : core_.held_task_ids()) hello->add_held_task_ids(id);
        }
        if (pending_result_) {
            for (auto id : pending_result_->task_ids()) hello->add_held_task_ids(id);
        }
        hello->set_agent_version(session_.agent_version);
        if (!send(std::move(hello_msg))) return;
        reader_ = std::thread([this] {
            v1::ServerMessage msg;
            while (stream_->Read(&msg)) {
                std::lock_guard lock(inbox_mu_);
                inbox_.push_back(msg);
            }
            reader_done_ = true;
        });
    }

    void disconnect(const std::string& why) {
        if (!stream_) return;
        // A stream the server ended keeps the server's status (e.g. PERMISSION_DENIED for a
        // robot id its certificate does not name); cancelling it first would say CANCELLED.
        if (!reader_done_) ctx_->TryCancel();
        if (reader_.joinable()) reader_.join();
        const auto status = stream_->Finish();
        if (welcomed_ || why != "shutdown") {
            spdlog::warn("{}: link to server lost ({}; {}: {})", robot_id_, why,
                         static_cast<int>(status.error_code()), status.error_message());
        }
        stream_.reset();
        ctx_.reset();
        welcomed_ = false;
        awaiting_answer_ = false;
        {
            std::lock_guard lock(inbox_mu_);
            inbox_.clear();
        }
        std::lock_guard lock(core_mu_);
        core_.outbox().mark_all_unsent();
        next_connect_ = domain::steady_now() + backoff_.next();
    }

    bool send(v1::RobotMessage msg) {
        if (!stream_) return false;
        msg.set_seq(++seq_);
        last_sent_seq_ = seq_;
        if (!stream_->Write(msg)) {
            disconnect("write failed");
            return false;
        }
        return true;
    }

    // ---- the control step ----

    void tick() {
        const auto sim_now = clock_.now();
        const domain::Seconds dt = sim_now - last_sim_now_;
        last_sim_now_ = sim_now;

        if (stream_) {
            std::deque<v1::ServerMessage> messages;
            {
                std::lock_guard lock(inbox_mu_);
                messages.swap(inbox_);
            }
            for (const auto& m : messages) {
                handle(m, sim_now);
                if (!stream_) break;
            }
            if (stream_ && reader_done_) {
                disconnect("stream ended");
            } else if (stream_ && !welcomed_ &&
                       domain::steady_now() - connect_started_ > session_.welcome_timeout) {
                disconnect("no Welcome");
            }
        }

        std::optional<TaskOutcome> outcome;
        std::optional<ChargeCall> charge;
        bool charging = false;
        {
            std::lock_guard lock(core_mu_);
            core_.step(dt, last_sim_now_);
            outcome = core_.take_outcome();
            charge = core_.take_charge_call();
            charging = core_.charging();
        }
        if (!charging && charge_thread_.joinable() && !charge_active_) charge_thread_.join();
        if (!charging && charge_active_) stop_charging();
        if (charge) start_charging(*charge);
        if (outcome) on_outcome(*outcome);

        if (!stream_ || !welcomed_) return;
        send_feedback();
        if (pending_result_ && !result_sent_ && domain::steady_now() >= result_resend_at_) {
            v1::RobotMessage m;
            *m.mutable_result() = *pending_result_;
            if (!send(std::move(m))) return;
            result_sent_ = true;
            pending_result_seq_ = seq_;
        }
        const auto steady = domain::steady_now();
        if (steady - last_state_ >= session_.state_every) {
            last_state_ = steady;
            v1::RobotMessage m;
            auto* s = m.mutable_state();
            {
                std::lock_guard lock(core_mu_);
                s->set_battery(core_.battery_pct());
                *s->mutable_pose() = common::to_proto(core_.pose());
                s->set_charging(core_.charging());
                s->set_current_task_id(core_.current_task_id());
            }
            if (!send(std::move(m))) return;
        }
        maybe_request_task(steady);
    }

    void handle(const v1::ServerMessage& m, domain::Timestamp sim_now) {
        switch (m.body_case()) {
            case v1::ServerMessage::kWelcome: on_welcome(m.welcome()); break;
            case v1::ServerMessage::kGoal: on_goal(m.goal(), sim_now); break;
            case v1::ServerMessage::kNoTask: {
                // A nudge (reply_to_seq 0) while a request is out: the answer is on its way.
                if (m.no_task().reply_to_seq() == 0 && awaiting_answer_) break;
                awaiting_answer_ = false;
                // Kept in simulated time: the clock, not this file, knows the speed.
                next_request_ = task_retry_at(clock_, m.no_task().retry_after_seconds());
                spdlog::debug("{}: no task ({}), retry in {:.1f} simulated s", robot_id_,
                              m.no_task().reason(), m.no_task().retry_after_seconds());
                break;
            }
            case v1::ServerMessage::kAck: {
                const auto& ack = m.ack();
                if (!ack.ok()) spdlog::warn("{}: server rejected message {}: {}", robot_id_, ack.seq(), ack.error());
                // A rejected measurement is never stored, however often it is sent: forgotten too.
                for (const auto& r : ack.rejected_measurements()) {
                    spdlog::warn("{}: measurement {} rejected ({}): {}", robot_id_, r.measurement_id(),
                                 r.reason(), r.message());
                }
                const auto ids = common::settled_measurement_ids(ack);
                {
                    std::lock_guard lock(core_mu_);
                    core_.outbox().acknowledge(ids);
                }
                on_result_ack(ack);
                break;
            }
            case v1::ServerMessage::kCancel: {
                const std::vector<int64_t> ids(m.cancel().task_ids().begin(), m.cancel().task_ids().end());
                std::lock_guard lock(core_mu_);
                if (core_.cancel(ids, m.cancel().reason())) {
                    spdlog::info("{}: task {} canceled by the server ({})", robot_id_, ids_text(ids), m.cancel().reason());
                }
                break;
            }
            case v1::ServerMessage::BODY_NOT_SET: break;
        }
    }

    /// The pending result is done with once the server stored it (ok). A refusal (ok = false:
    /// the database is away) keeps it and sends it again a second later, until it is stored;
    /// the server keeps one copy per attempt token meanwhile.
    void on_result_ack(const v1::Ack& ack) {
        if (!pending_result_ || !result_sent_ || ack.seq() != pending_result_seq_) return;
        result_sent_ = false;
        if (ack.ok() || ++result_refusals_ > kMaxResultResends) {
            if (!ack.ok()) spdlog::warn("{}: giving up on a result the server keeps refusing", robot_id_);
            pending_result_.reset();
            result_refusals_ = 0;
            return;
        }
        result_resend_at_ = domain::steady_now() + kResultResendDelay;
        spdlog::info("{}: result for task {} not stored by the server, resending in {} ms", robot_id_,
                     ids_text(std::vector<int64_t>(pending_result_->task_ids().begin(),
                                                   pending_result_->task_ids().end())),
                     kResultResendDelay.count());
    }

    void on_welcome(const v1::Welcome& w) {
        welcomed_ = true;
        backoff_.reset();
        if (w.has_clock()) {
            common::apply_clock_info(w.clock(), clock_);
            last_sim_now_ = clock_.now();  // the clock may jump: no motion for the jump
            next_request_ = {};            // a retry time on the old time line means nothing
        }
        const std::vector<int64_t> listed(w.held_task_ids().begin(), w.held_task_ids().end());
        auto is_listed = [&](const std::vector<int64_t>& ids) {
            return std::any_of(ids.begin(), ids.end(), [&](int64_t id) {
                return std::find(listed.begin(), listed.end(), id) != listed.end();
            });
        };
        {
            std::lock_guard lock(core_mu_);
            if (core_.busy() && !is_listed(core_.held_task_ids())) {
                spdlog::warn("{}: server does not list task {} any more, dropping it", robot_id_,
                             ids_text(core_.held_task_ids()));
                core_.drop_task();
            }
        }
        if (pending_result_) {
            const std::vector<int64_t> ids(pending_result_->task_ids().begin(), pending_result_->task_ids().end());
            if (is_listed(ids)) {
                result_sent_ = false;  // resend
            } else {
                pending_result_.reset();
            }
        }
        spdlog::info("{}: connected (speed {:.1f}x, lease {:.0f} s, {} held)", robot_id_, clock_.speed(),
                     w.lease_seconds(), listed.size());
    }

    void on_goal(const v1::TaskGoal& g, domain::Timestamp sim_now) {
        awaiting_answer_ = false;
        auto task = from_proto(g);
        absl::Status status;
        {
            std::lock_guard lock(core_mu_);
            status = core_.assign(task, sim_now);
        }
        if (!status.ok()) {
            spdlog::warn("{}: rejecting task {}: {}", robot_id_, ids_text(task.task_ids), std::string(status.message()));
            TaskOutcome o{task.task_ids, task.kind, false, std::string(status.message()), task.attempt_token, 0};
            on_outcome(o);
            return;
        }
        spdlog::info("{}: task {} received: {} with {} goal(s), {} waypoints, token {}{}", robot_id_,
                     ids_text(task.task_ids), to_string(task.kind), task.goals.size(), task.path.size(),
                     task.attempt_token, g.explanation().empty() ? "" : " (" + g.explanation() + ")");
    }

    void on_outcome(const TaskOutcome& o) {
        v1::TaskResult r;
        for (auto id : o.task_ids) r.add_task_ids(id);
        r.set_type(kind_to_proto(o.kind));
        r.set_succeeded(o.succeeded);
        r.set_description(o.description);
        r.set_attempt_token(o.attempt_token);
        r.set_goals_reached(o.goals_reached);
        add_task_odometry(o, r);
        {
            std::lock_guard lock(core_mu_);
            r.set_battery(core_.battery_pct());
            *r.mutable_pose() = common::to_proto(core_.pose());
        }
        spdlog::info("{}: task {} finished: {} ({}), {} goal(s) reached, battery {:.1f}%", robot_id_,
                     ids_text(o.task_ids), o.succeeded ? "succeeded" : "failed", o.description,
                     o.goals_reached, r.battery());
        // A newer result replaces an unacknowledged older one only after that one went out.
        pending_result_ = r;
        result_sent_ = false;
    }

    // The attempt's driving per task id, for the server's energy and distance accounting.
    static void add_task_odometry(const TaskOutcome& o, v1::TaskResult& r) {
        for (const auto& leg : o.task_odometry) {
            auto* out = r.add_task_odometry();
            out->set_distance_m(leg.distance_m);
            out->set_rotation_rad(leg.rotation_rad);
            out->set_energy_pct(leg.energy_pct);
            out->set_drive_seconds(leg.drive_s);
        }
    }

    void send_feedback() {
        std::vector<OutgoingMeasurement> due;
        v1::RobotMessage m;
        auto* f = m.mutable_feedback();
        {
            std::lock_guard lock(core_mu_);
            due = core_.outbox().take_due(domain::steady_now());
            if (due.empty()) return;
            f->set_task_id(core_.current_task_id());
            if (const auto& t = core_.task()) f->set_attempt_token(t->attempt_token);
            *f->mutable_pose() = common::to_proto(core_.pose());
            f->set_battery(core_.battery_pct());
        }
        std::size_t in_message = 0;
        for (const auto& d : due) {
            auto* dm = f->add_measurements();
            dm->set_robot_id(robot_id_);
            dm->set_door_id(d.observation.door_id);
            *dm->mutable_measured_at() = common::to_proto(d.observation.measured_at);
            dm->set_open(d.observation.open);
            dm->set_measurement_id(d.id);
            if (++in_message == kMaxMeasurementsPerFeedback) {
                v1::RobotMessage copy = m;
                if (!send(std::move(copy))) return;
                f->clear_measurements();
                in_message = 0;
            }
        }
        if (in_message > 0) send(std::move(m));
    }

    void maybe_request_task(Steady::time_point steady) {
        bool busy = false;
        v1::RobotMessage m;
        {
            std::lock_guard lock(core_mu_);
            busy = core_.busy();
            auto* r = m.mutable_task_request();
            r->set_battery(core_.battery_pct());
            *r->mutable_pose() = common::to_proto(core_.pose());
            r->set_robot_id(robot_id_);
        }
        if (busy || (pending_result_ && !result_sent_) || clock_.now() < next_request_) return;
        if (awaiting_answer_ && steady - request_sent_ < session_.request_timeout) return;
        if (send(std::move(m))) {
            awaiting_answer_ = true;
            request_sent_ = steady;
        }
    }

    // ---- simulator: door broadcast and charging ----

    void door_loop() {
        common::Backoff backoff(session_.backoff_initial, session_.backoff_max,
                                static_cast<unsigned>(std::hash<std::string>{}(robot_id_)) + 1);
        bool warned = false;
        while (!common::Shutdown::requested()) {
            grpc::ClientContext ctx;
            doors_cancel_.set(&ctx);
            v1::SubscribeDoorsRequest req;
            req.set_robot_id(robot_id_);
            auto reader = doors_stub_->Subscribe(&ctx, req);
            v1::DoorBroadcast b;
            bool got_any = false;
            while (reader->Read(&b)) {
                if (!got_any) {
                    spdlog::info("{}: receiving the door broadcast ({} doors)", robot_id_, b.doors_size());
                    warned = false;
                    backoff.reset();
                }
                got_any = true;
                std::vector<DoorReading> doors;
                doors.reserve(static_cast<std::size_t>(b.doors_size()));
                for (const auto& d : b.doors()) {
                    doors.push_back({d.door_id(), common::from_proto(d.position()), d.open(),
                                     common::from_proto(d.timestamp())});
                }
                std::lock_guard lock(core_mu_);
                core_.set_doors(std::move(doors));
            }
            const auto status = reader->Finish();
            doors_cancel_.set(nullptr);
            {
                std::lock_guard lock(core_mu_);
                core_.clear_doors();
            }
            if (common::Shutdown::requested()) break;
            if (!warned) {
                spdlog::warn("{}: door broadcast unavailable ({}), retrying", robot_id_, status.error_message());
                warned = true;
            }
            common::Shutdown::wait_for(backoff.next());
        }
    }

    void start_charging(const ChargeCall& call) {
        stop_charging();
        charge_active_ = true;
        charge_thread_ = std::thread([this, call] {
            grpc::ClientContext ctx;
            charge_cancel_.set(&ctx);
            v1::ChargeRequest req;
            req.set_station_id(call.station_id);
            req.set_robot_id(robot_id_);
            req.set_battery(call.battery_pct);
            req.set_charge_to(call.charge_to_pct);
            spdlog::info("{}: charging at station {} from {:.1f}% to {:.1f}%", robot_id_, call.station_id,
                         call.battery_pct, call.charge_to_pct);
            auto reader = charge_stub_->Charge(&ctx, req);
            v1::ChargeProgress p;
            while (reader->Read(&p)) {
                std::lock_guard lock(core_mu_);
                core_.charging_progress(p.battery());
            }
            const auto status = reader->Finish();
            charge_cancel_.set(nullptr);
            {
                std::lock_guard lock(core_mu_);
                core_.charging_finished(status.ok(), status.error_message());
            }
            charge_active_ = false;
        });
    }

    void stop_charging() {
        charge_cancel_.cancel();
        if (charge_thread_.joinable()) charge_thread_.join();
        charge_active_ = false;
    }

    SessionConfig session_;
    std::string robot_id_;
    std::mutex core_mu_;
    RobotCore core_;
    domain::ScaledClock clock_;
    domain::Timestamp last_sim_now_;

    std::unique_ptr<v1::RobotLink::Stub> link_stub_;
    std::unique_ptr<v1::DoorSensors::Stub> doors_stub_;
    std::unique_ptr<v1::ChargingStations::Stub> charge_stub_;
    common::Backoff backoff_;

    std::unique_ptr<grpc::ClientContext> ctx_;
    std::unique_ptr<grpc::ClientReaderWriter<v1::RobotMessage, v1::ServerMessage>> stream_;
    std::thread reader_;
    std::atomic<bool> reader_done_{false};
    std::mutex inbox_mu_;
    std::deque<v1::ServerMessage> inbox_;
    uint64_t seq_ = 0;
    uint64_t last_sent_seq_ = 0;
    bool welcomed_ = false;
    Steady::time_point connect_started_;
    Steady::time_point next_connect_;
    domain::Timestamp next_request_{};  ///< simulated time of the next task request after a NoTask
    Steady::time_point request_sent_;
    Steady::time_point last_state_;
    bool awaiting_answer_ = false;

    std::optional<v1::TaskResult> pending_result_;
    bool result_sent_ = false;
    uint64_t pending_result_seq_ = 0;
    Steady::time_point result_resend_at_;  ///< after a refusal, the result goes out again then
    int result_refusals_ = 0;

    CancelSlot doors_cancel_;
    CancelSlot charge_cancel_;
    std::thread charge_thread_;
    std::atomic<bool> charge_active_{false};
};

RobotSession::RobotSession(SessionConfig session, RobotConfig robot, domain::Pose2 start,
                           double battery_pct, std::shared_ptr<grpc::Channel> server,
                           std::shared_ptr<grpc::Channel> sim)
    : impl_(std::make_unique<Impl>(session, std::move(robot), start, battery_pct, std::move(server),
                                   std::move(sim))) {}

RobotSession::~RobotSession() = default;

void RobotSession::run() { impl_->run(); }

}  // namespace roomwise::agent
