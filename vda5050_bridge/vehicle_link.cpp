#include "vda5050_bridge/vehicle_link.hpp"

#include <grpcpp/grpcpp.h>

#include <algorithm>
#include <atomic>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "absl/strings/str_cat.h"
#include "common/backoff.hpp"
#include "domain/clock.hpp"
#include "common/proto_convert.hpp"
#include "robot_agent/task_proto.hpp"
#include "robot_agent/task_retry.hpp"
#include "common/shutdown.hpp"
#include "robot_agent/measurement_outbox.hpp"
#include "roomwise/v1/robot_link.grpc.pb.h"
#include "spdlog/spdlog.h"
#include "vda5050_bridge/door_actions.hpp"
#include "vda5050_bridge/factsheet_proto.hpp"
#include "vda5050_bridge/factsheet_request.hpp"
#include "vda5050_bridge/messages.hpp"
#include "vda5050_bridge/order_tracker.hpp"
#include "vda5050_bridge/version.hpp"

namespace roomwise::vda5050 {
namespace {

namespace v1 = roomwise::v1;
using Steady = std::chrono::steady_clock;

constexpr std::size_t kMaxMeasurementsPerFeedback = 200;
constexpr std::size_t kMaxRememberedObservations = 10000;
constexpr std::chrono::seconds kCleanupEvery{5};
constexpr std::chrono::seconds kResendAfter{3};
constexpr std::chrono::seconds kSameReading{2};
constexpr std::chrono::seconds kFactsheetRetryAfter{5};  ///< after the server refused to store it

using agent::from_proto;
using agent::ids_text;
using agent::kind_to_proto;

bool overlaps(const std::vector<int64_t>& a, const std::vector<int64_t>& b) {
    return std::any_of(a.begin(), a.end(),
                       [&](int64_t x) { return std::find(b.begin(), b.end(), x) != b.end(); });
}

}  // namespace

class VehicleLink::Impl {
public:
    Impl(VehicleLinkConfig config, std::shared_ptr<grpc::Channel> server,
         MessagePublisher& publisher)
        : config_(std::move(config)),
          publisher_(publisher),
          stub_(v1::RobotLink::NewStub(server)),
          outbox_(first_measurement_id(), std::chrono::milliseconds(3000)),
          backoff_(std::chrono::milliseconds(200), std::chrono::milliseconds(5000),
                   static_cast<unsigned>(std::hash<std::string>{}(config_.robot_id))) {}

    void deliver(Topic topic, nlohmann::json message) {
        std::lock_guard lock(mqtt_mu_);
        mqtt_inbox_.emplace_back(topic, std::move(message));
    }

    void run() {
        auto next_tick = domain::steady_now();
        while (!common::Shutdown::requested()) {
            tick();
            next_tick += config_.tick;
            const auto now = domain::steady_now();
            if (next_tick < now) next_tick = now;
            common::Shutdown::wait_for(
                std::chrono::duration_cast<std::chrono::milliseconds>(next_tick - now));
        }
        disconnect("shutdown");
    }

private:
    static uint64_t first_measurement_id() {
        return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                         domain::wall_now().time_since_epoch())
                                         .count());
    }

    const std::string& id() const { return config_.robot_id; }

    // ---- VDA 5050 side ----

    Header header(Topic t) {
        return Header{publisher_.next_header_id(config_.vehicle, t), domain::wall_now(),
                      config_.vehicle};
    }

    void publish_instant(const std::string& type, const std::string& action_id) {
        InstantActions ia{header(Topic::kInstantActions),
                          {Action{type, action_id, BlockingType::kNone, {}, ""}}};
        if (auto st = publisher_.publish(config_.vehicle, Topic::kInstantActions, to_json(ia));
            !st.ok()) {
            spdlog::warn("{}: {}", id(), std::string(st.message()));
        }
    }

    void on_vehicle_message(Topic topic, const nlohmann::json& j) {
        switch (topic) {
            case Topic::kConnection: {
                auto c = parse_connection(j);
                if (!c.ok()) break;
                const bool online = c->state == ConnectionState::kOnline;
                if (online != vehicle_online_) {
                    spdlog::info("{}: vehicle {} is {}", id(), config_.vehicle.serial_number,
                                 to_string(c->state));
                }
                if (online && !vehicle_online_) {
                    online_since_ = domain::steady_now();
                    last_factsheet_request_.reset();
                }
                vehicle_online_ = online;
                if (!online) {
                    online_since_.reset();
                    if (tracker_) {
                        spdlog::warn("{}: vehicle went {} during task {}; the server requeues it",
                                     id(), to_string(c->state),
                                     ids_text(tracker_->plan().task.task_ids));
                    }
                    tracker_.reset();
                    last_state_.reset();
                    disconnect(to_string(c->state));
                }
                break;
            }
            case Topic::kState: {
                auto s = parse_state(j);
                if (!s.ok()) {
                    spdlog::warn("{}: state not usable: {}", id(),
                                 std::string(s.status().message()));
                    break;
                }
                on_state(*s);
                break;
            }
            case Topic::kFactsheet: {
                auto f = parse_factsheet(j);  // main checked it: it parses
                if (!f.ok()) break;
                if (factsheet_ != *f) {
                    spdlog::info("{}: factsheet: {}", id(), f->text());
                    factsheet_ = std::move(*f);
                    factsheet_sent_ = false;  // the server gets it in Hello or as an update
                }
                break;
            }
            default:
                break;
        }
    }

    void on_state(const State& s) {
        last_state_ = s;
        // A vehicle that reports state is connected, even if its retained ONLINE was lost.
        for (const auto& o : door_observations(s)) {
            const auto key = std::make_pair(o.door_id, o.measured_at);
            if (!seen_observations_.insert(key).second) continue;
            last_seen_[o.door_id] = o;
            add_measurement(o);
        }
        if (seen_observations_.size() > kMaxRememberedObservations) seen_observations_.clear();
        if (!tracker_) return;
        auto step = tracker_->on_state(s);
        for (const auto& o : step.observations) {
            // A vehicle that reports the doors it passes has usually reported this one at the
            // same moment: one measurement, not two.
            auto seen = last_seen_.find(o.door_id);
            if (seen != last_seen_.end() && seen->second.open == o.open &&
                std::chrono::abs(seen->second.measured_at - o.measured_at) < kSameReading) {
                continue;
            }
            add_measurement(o);
        }
        if (step.release_more) {
            if (auto update =
                    release_more(tracker_->plan(), config_.orders, header(Topic::kOrder))) {
                spdlog::info("{}: order {} update {} releases up to node {}", id(),
                             update->order_id, update->order_update_id,
                             tracker_->plan().last_released_sequence_id());
                publish_order(*update);
                last_order_ = *update;
                last_order_published_ = domain::steady_now();
            }
        }
        if (step.cancel_vehicle_order)
            publish_instant("cancelOrder", absl::StrCat("cancel-", tracker_->plan().order_id));
        if (step.outcome) {
            if (step.outcome->succeeded && step.outcome->kind == agent::TaskKind::kCharging) {
                publish_instant("stopCharging",
                                absl::StrCat("stop-charging-", tracker_->plan().order_id));
            }
            on_outcome(*step.outcome);
            tracker_.reset();
        }
    }

    void add_measurement(agent::DoorObservation o) {
        o.measured_at = server_clock_.at(o.measured_at);  // the vehicle's wall UTC -> server time
        outbox_.add(o);
    }

    void publish_order(const Order& order) {
        if (auto st = publisher_.publish(config_.vehicle, Topic::kOrder, to_json(order));
            !st.ok()) {
            spdlog::warn("{}: order {} not published: {}", id(), order.order_id,
                         std::string(st.message()));
        }
    }

    // ---- RobotLink side ----

    void connect() {
        ctx_ = std::make_unique<grpc::ClientContext>();
        stream_ = stub_->Connect(ctx_.get());
        seq_ = 0;
        welcomed_ = false;
        reader_done_ = false;
        connect_started_ = domain::steady_now();
        v1::RobotMessage m;
        auto* hello = m.mutable_hello();
        hello->set_robot_id(id());
        fill_battery_pose(hello->mutable_pose(), [&](double b) { hello->set_battery(b); });
        if (tracker_) {
            for (auto t : tracker_->plan().task.task_ids) hello->add_held_task_ids(t);
        }
        if (pending_result_) {
            for (auto t : pending_result_->task_ids()) hello->add_held_task_ids(t);
        }
        hello->set_agent_version(absl::StrCat(config_.bridge_version, " (VDA 5050 ",
                                              kProtocolVersion, " ", config_.vehicle.manufacturer,
                                              "/", config_.vehicle.serial_number, ")"));
        if (factsheet_) *hello->mutable_factsheet() = to_proto(*factsheet_);
        factsheet_sent_ = factsheet_.has_value();
        if (!send(std::move(m))) return;
        factsheet_seq_ = factsheet_sent_ ? seq_ : 0;
        reader_ = std::thread([this] {
            v1::ServerMessage msg;
            while (stream_->Read(&msg)) {
                std::lock_guard lock(server_mu_);
                server_inbox_.push_back(msg);
            }
            reader_done_ = true;
        });
    }


    template <typename SetBattery>
    void fill_battery_pose(v1::Pose* pose, SetBattery set_battery) const {
        if (!last_state_) return;
        set_battery(std::clamp(last_state_->battery_charge_pct, 0.0, 100.0));
        if (last_state_->position) {
            *pose = common::to_proto(domain::Pose2{last_state_->position->x_m,
                                                  last_state_->position->y_m,
                                                  last_state_->position->theta_rad});
        }
    }

    void disconnect(const std::string& why) {
        if (!stream_) return;
        if (!reader_done_) ctx_->TryCancel();
        if (reader_.joinable()) reader_.join();
        const auto status = stream_->Finish();
        spdlog::info("{}: RobotLink stream closed ({}; {})", id(), why, status.error_message());
        stream_.reset();
        ctx_.reset();
        welcomed_ = false;
        awaiting_answer_ = false;
        {
            std::lock_guard lock(server_mu_);
            server_inbox_.clear();
        }
        outbox_.mark_all_unsent();
        next_connect_ = domain::steady_now() + backoff_.next();
    }

    bool send(v1::RobotMessage msg) {
        if (!stream_) return false;
        msg.set_seq(++seq_);
        if (!stream_->Write(msg)) {
            disconnect("write failed");
            return false;
        }
        return true;
    }

    void tick() {
        std::deque<std::pair<Topic, nlohmann::json>> vehicle_messages;
        {
            std::lock_guard lock(mqtt_mu_);
            vehicle_messages.swap(mqtt_inbox_);
        }
        for (const auto& [topic, j] : vehicle_messages) on_vehicle_message(topic, j);

        // The stream is open while the vehicle is online and has told us where it is.
        if (!stream_ && vehicle_online_ && last_state_ && domain::steady_now() >= next_connect_)
            connect();
        if (stream_) {
            std::deque<v1::ServerMessage> messages;
            {
                std::lock_guard lock(server_mu_);
                messages.swap(server_inbox_);
            }
            for (const auto& m : messages) {
                handle(m);
                if (!stream_) break;
            }
            if (stream_ && reader_done_) {
                disconnect("stream ended");
            } else if (stream_ && !welcomed_ &&
                       domain::steady_now() - connect_started_ > config_.welcome_timeout) {
                disconnect("no Welcome");
            }
        }
        check_timeouts();
        maybe_request_factsheet();
        if (!stream_ || !welcomed_) return;
        send_factsheet();
        send_feedback();
        if (pending_result_ && !result_sent_) {
            v1::RobotMessage m;
            *m.mutable_result() = *pending_result_;
            if (!send(std::move(m))) return;
            result_sent_ = true;
            pending_result_seq_ = seq_;
        }
        const auto steady = domain::steady_now();
        if (steady - last_robot_state_ >= config_.state_every) {
            last_robot_state_ = steady;
            v1::RobotMessage m;
            auto* s = m.mutable_state();
            fill_battery_pose(s->mutable_pose(), [&](double b) { s->set_battery(b); });
            s->set_charging(last_state_ && last_state_->charging);
            s->set_current_task_id(tracker_ ? tracker_->current_task_id() : 0);
            if (!send(std::move(m))) return;
        }
        maybe_request_task(steady);
    }

    void check_timeouts() {
        if (!tracker_) return;
        const auto now = domain::steady_now();
        // order is QoS 0: an order (update) the vehicle does not show after kResendAfter is
        // sent again (a vehicle discards a repeat of an update it has, VDA 5050 6.6.1).
        const bool missing_order = !tracker_->accepted();
        const bool missing_update = tracker_->accepted() && last_state_ &&
                                    last_state_->order_id == tracker_->plan().order_id &&
                                    last_state_->order_update_id < tracker_->plan().update_id;
        if (last_order_ && (missing_order || missing_update) &&
            now - last_order_published_ > kResendAfter) {
            last_order_->header = header(Topic::kOrder);
            spdlog::info("{}: vehicle does not show order {} update {} yet: sending it again", id(),
                         last_order_->order_id, last_order_->order_update_id);
            publish_order(*last_order_);
            last_order_published_ = now;
        }
        if (!tracker_->accepted() && now - order_sent_ > config_.accept_timeout) {
            on_outcome(tracker_->give_up(absl::StrCat("vehicle did not take order ",
                                                      tracker_->plan().order_id, " within ",
                                                      config_.accept_timeout.count(), " ms")));
            tracker_.reset();
        } else if (cancel_sent_ && now - *cancel_sent_ > config_.accept_timeout) {
            on_outcome(tracker_->give_up("canceled"));
            tracker_.reset();
        }
    }

    void handle(const v1::ServerMessage& m) {
        switch (m.body_case()) {
            case v1::ServerMessage::kWelcome:
                on_welcome(m.welcome());
                break;
            case v1::ServerMessage::kGoal:
                on_goal(m.goal());
                break;
            case v1::ServerMessage::kNoTask: {
                if (m.no_task().reply_to_seq() == 0 && awaiting_answer_) break;
                awaiting_answer_ = false;
                // Kept in server time: the clock, not this file, knows the speed.
                next_request_ = agent::task_retry_at(server_clock_, m.no_task().retry_after_seconds());
                break;
            }
            case v1::ServerMessage::kAck: {
                const auto& ack = m.ack();
                if (!ack.ok())
                    spdlog::warn("{}: server rejected message {}: {}", id(), ack.seq(),
                                 ack.error());
                outbox_.acknowledge(common::settled_measurement_ids(ack));
                if (factsheet_seq_ != 0 && ack.seq() == factsheet_seq_) {
                    factsheet_seq_ = 0;
                    if (!ack.ok()) {  // not stored (store away): send it again later
                        factsheet_sent_ = false;
                        factsheet_retry_at_ = domain::steady_now() + kFactsheetRetryAfter;
                    }
                }
                if (pending_result_ && result_sent_ && ack.seq() == pending_result_seq_) {
                    result_sent_ = false;
                    if (ack.ok()) pending_result_.reset();
                }
                break;
            }
            case v1::ServerMessage::kCancel: {
                const std::vector<int64_t> ids(m.cancel().task_ids().begin(),
                                               m.cancel().task_ids().end());
                if (tracker_ && overlaps(ids, tracker_->plan().task.task_ids) && !cancel_sent_) {
                    const auto action_id = absl::StrCat("cancel-", tracker_->plan().order_id);
                    spdlog::info("{}: task {} canceled by the server ({}): cancelOrder", id(),
                                 ids_text(ids), m.cancel().reason());
                    publish_instant("cancelOrder", action_id);
                    tracker_->cancel(action_id);
                    cancel_sent_ = domain::steady_now();
                }
                break;
            }
            case v1::ServerMessage::BODY_NOT_SET:
                break;
        }
    }

    void on_welcome(const v1::Welcome& w) {
        welcomed_ = true;
        backoff_.reset();
        if (w.has_clock()) {
            common::apply_clock_info(w.clock(), server_clock_);
            next_request_ = {};  // a retry time on the old time line means nothing
        }
        const std::vector<int64_t> listed(w.held_task_ids().begin(), w.held_task_ids().end());
        if (tracker_ && !overlaps(tracker_->plan().task.task_ids, listed)) {
            spdlog::warn("{}: server does not list task {} any more: cancelOrder", id(),
                         ids_text(tracker_->plan().task.task_ids));
            publish_instant("cancelOrder", absl::StrCat("cancel-", tracker_->plan().order_id));
            tracker_.reset();
        }
        if (pending_result_) {
            const std::vector<int64_t> ids(pending_result_->task_ids().begin(),
                                           pending_result_->task_ids().end());
            if (!overlaps(ids, listed)) pending_result_.reset();
            result_sent_ = false;
        }
        spdlog::info("{}: connected to the server for vehicle {}/{} (speed {:.1f}x, {} held)", id(),
                     config_.vehicle.manufacturer, config_.vehicle.serial_number,
                     server_clock_.speed(), listed.size());
    }

    void on_goal(const v1::TaskGoal& g) {
        awaiting_answer_ = false;
        auto task = from_proto(g);
        if (tracker_ || task.goals.empty() || !last_state_ || !last_state_->position) {
            const std::string why =
                tracker_             ? absl::StrCat("vehicle is already running task ",
                                                    ids_text(tracker_->plan().task.task_ids))
                : task.goals.empty() ? std::string("task goal has no goals")
                                     : std::string("vehicle has not reported its position");
            spdlog::warn("{}: rejecting task {}: {}", id(), ids_text(task.task_ids), why);
            on_outcome(agent::TaskOutcome{
                task.task_ids, task.kind, false, why, task.attempt_token, 0, {}});
            return;
        }
        const auto& p = *last_state_->position;
        auto plan = plan_order(task, domain::Pose2{p.x_m, p.y_m, p.theta_rad}, config_.orders);
        const auto order = first_order(plan, config_.orders, header(Topic::kOrder));
        spdlog::info("{}: task {} ({}, token {}) -> order {} with {} nodes ({} released)", id(),
                     ids_text(task.task_ids), agent::to_string(task.kind), task.attempt_token,
                     order.order_id, order.nodes.size(), plan.released);
        tracker_.emplace(std::move(plan));
        order_sent_ = domain::steady_now();
        cancel_sent_.reset();
        publish_order(order);
        last_order_ = order;
        last_order_published_ = order_sent_;
    }

    void on_outcome(const agent::TaskOutcome& o) {
        v1::TaskResult r;
        for (auto t : o.task_ids) r.add_task_ids(t);
        r.set_type(kind_to_proto(o.kind));
        r.set_succeeded(o.succeeded);
        r.set_description(o.description);
        r.set_attempt_token(o.attempt_token);
        r.set_goals_reached(o.goals_reached);
        fill_battery_pose(r.mutable_pose(), [&](double b) { r.set_battery(b); });
        spdlog::info("{}: task {} finished: {} ({}), {} goal(s) reached", id(),
                     ids_text(o.task_ids), o.succeeded ? "succeeded" : "failed", o.description,
                     o.goals_reached);
        pending_result_ = r;
        result_sent_ = false;
        cancel_sent_.reset();
        last_cleanup_ = domain::steady_now();  // a cancelOrder may be on its way already
    }

    /// A factsheet that changed (or arrived) after Hello, or that the server could not store.
    void send_factsheet() {
        if (!factsheet_ || factsheet_sent_ || domain::steady_now() < factsheet_retry_at_) return;
        v1::RobotMessage m;
        *m.mutable_factsheet() = to_proto(*factsheet_);
        if (!send(std::move(m))) return;
        factsheet_sent_ = true;
        factsheet_seq_ = seq_;
        spdlog::info("{}: factsheet sent to the server", id());
    }

    void maybe_request_factsheet() {
        const auto now = domain::steady_now();
        if (!factsheet_request_due(FactsheetRequestPolicy{}, factsheet_.has_value(), online_since_,
                                   last_factsheet_request_, now)) {
            return;
        }
        last_factsheet_request_ = now;
        spdlog::info("{}: no factsheet from vehicle {} yet: factsheetRequest", id(),
                     config_.vehicle.serial_number);
        publish_instant("factsheetRequest", absl::StrCat("factsheet-request-", ++factsheet_requests_));
    }

    void send_feedback() {
        const auto due = outbox_.take_due(domain::steady_now());
        if (due.empty()) return;
        v1::RobotMessage m;
        auto* f = m.mutable_feedback();
        f->set_task_id(tracker_ ? tracker_->current_task_id() : 0);
        if (tracker_) f->set_attempt_token(tracker_->plan().task.attempt_token);
        fill_battery_pose(f->mutable_pose(), [&](double b) { f->set_battery(b); });
        std::size_t in_message = 0;
        for (const auto& d : due) {
            auto* dm = f->add_measurements();
            dm->set_robot_id(id());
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
        if (tracker_ || pending_result_ || server_clock_.now() < next_request_ || !last_state_) return;
        // VDA 5050: a new order only once the vehicle finished (or dropped) the last one. A
        // vehicle still holding nodes of an order we are done with (a lost cancelOrder at QoS 0,
        // or an order from before a bridge restart) is told again every few seconds.
        if (!last_state_->node_states.empty()) {
            if (steady - last_cleanup_ >= kCleanupEvery) {
                last_cleanup_ = steady;
                spdlog::info("{}: vehicle still holds order {} that no task needs: cancelOrder",
                             id(), last_state_->order_id);
                publish_instant("cancelOrder",
                                absl::StrCat("cleanup-", last_state_->order_id, "-", ++cleanups_));
            }
            return;
        }
        if (last_state_->driving) return;
        if (awaiting_answer_ && steady - request_sent_ < config_.request_timeout) return;
        v1::RobotMessage m;
        auto* r = m.mutable_task_request();
        fill_battery_pose(r->mutable_pose(), [&](double b) { r->set_battery(b); });
        r->set_robot_id(id());
        if (send(std::move(m))) {
            awaiting_answer_ = true;
            request_sent_ = steady;
        }
    }

    VehicleLinkConfig config_;
    MessagePublisher& publisher_;
    std::unique_ptr<v1::RobotLink::Stub> stub_;
    agent::MeasurementOutbox outbox_;
    common::Backoff backoff_;
    domain::ScaledClock server_clock_;  ///< the server's (ClockInfo); real time until Welcome

    std::mutex mqtt_mu_;
    std::deque<std::pair<Topic, nlohmann::json>> mqtt_inbox_;
    bool vehicle_online_ = false;
    std::optional<State> last_state_;
    std::optional<Factsheet> factsheet_;
    bool factsheet_sent_ = false;  ///< in the Hello or an update the server has not refused
    uint64_t factsheet_seq_ = 0;   ///< the seq of the message that carried it, until acked
    Steady::time_point factsheet_retry_at_{};
    std::optional<Steady::time_point> online_since_;
    std::optional<Steady::time_point> last_factsheet_request_;
    uint64_t factsheet_requests_ = 0;
    std::set<std::pair<int, domain::Timestamp>> seen_observations_;
    std::map<int, agent::DoorObservation> last_seen_;  ///< latest doorState information per door
    std::optional<OrderTracker> tracker_;
    Steady::time_point order_sent_;
    std::optional<Order> last_order_;  ///< the last order (update) published, for resending
    Steady::time_point last_order_published_;
    std::optional<Steady::time_point> cancel_sent_;

    std::unique_ptr<grpc::ClientContext> ctx_;
    std::unique_ptr<grpc::ClientReaderWriter<v1::RobotMessage, v1::ServerMessage>> stream_;
    std::thread reader_;
    std::atomic<bool> reader_done_{false};
    std::mutex server_mu_;
    std::deque<v1::ServerMessage> server_inbox_;
    uint64_t seq_ = 0;
    bool welcomed_ = false;
    Steady::time_point connect_started_;
    Steady::time_point next_connect_;
    domain::Timestamp next_request_{};  ///< server time of the next task request after a NoTask
    Steady::time_point request_sent_;
    Steady::time_point last_robot_state_;
    bool awaiting_answer_ = false;
    std::optional<v1::TaskResult> pending_result_;
    bool result_sent_ = false;
    uint64_t pending_result_seq_ = 0;
    Steady::time_point last_cleanup_;
    int cleanups_ = 0;
};


VehicleLink::VehicleLink(VehicleLinkConfig config, std::shared_ptr<grpc::Channel> server,
                         MessagePublisher& publisher)
    : impl_(std::make_unique<Impl>(std::move(config), std::move(server), publisher)) {}

VehicleLink::~VehicleLink() = default;

void VehicleLink::deliver(Topic topic, nlohmann::json message) {
    impl_->deliver(topic, std::move(message));
}

void VehicleLink::run() { impl_->run(); }

}  // namespace roomwise::vda5050
