#include "hostile_fixture.hpp"

namespace roomwise::api::testing {

using ::testing::HasSubstr;

const std::vector<std::string>& injection_strings() {
    static const std::vector<std::string> k = {
        "'; DROP TABLE tasks; --",
        "Robert'); DELETE FROM tasks WHERE ('1'='1",
        "\" OR \"1\"=\"1",
        "' OR 1=1 --",
        "\\'; TRUNCATE tasks CASCADE; --\\",
        "$1, $2); DROP TABLE robots; --",
        "%s%s%s%n%x",
        "back\\slash \\\\ and \\0 and \\x00",
        "line\nbreak\ttab\r\n",
        "E'\\x27' || chr(39)",
        "{{7*7}} ${7*7} <script>alert(1)</script>",
        "\xc3\xa9t\xc3\xa9 \xe2\x9c\x93 \xf0\x9f\xa4\x96",  // valid UTF-8: e-acute, check, robot
    };
    return k;
}

void HostileTest::SetUp() {
    auto channel = ServerEnvironment::get().channel();
    tasks_ = v1::TaskService::NewStub(channel);
    env_ = v1::EnvironmentService::NewStub(channel);
    weights_ = v1::WeightsService::NewStub(channel);
    link_ = v1::RobotLink::NewStub(channel);
    http_ = std::make_unique<httplib::Client>("127.0.0.1", ServerEnvironment::get().http_port());
    http_->set_read_timeout(30, 0);
    http_->set_connection_timeout(5, 0);
    http_->set_keep_alive(true);
    ASSERT_TRUE(weights_->GetWeights(context().get(), {}, &original_weights_).ok());
    v1::UpdateWeightsRequest w;
    *w.mutable_weights() = original_weights_;
    w.mutable_weights()->mutable_thresholds()->set_gather_enabled(false);
    v1::Weights out;
    auto st = weights_->UpdateWeights(context().get(), w, &out);
    ASSERT_TRUE(st.ok()) << st.error_message();
    cancel_all_pending();
}

void HostileTest::TearDown() {
    v1::UpdateWeightsRequest w;
    *w.mutable_weights() = original_weights_;
    v1::Weights out;
    EXPECT_TRUE(weights_->UpdateWeights(context().get(), w, &out).ok());
}

std::vector<v1::Task> HostileTest::all_tasks() {
    std::vector<v1::Task> out;
    std::string token;
    do {
        v1::ListTasksRequest req;
        req.set_page_size(1000);
        req.set_page_token(token);
        v1::ListTasksResponse resp;
        auto st = tasks_->ListTasks(context(30).get(), req, &resp);
        EXPECT_TRUE(st.ok()) << st.error_message();
        if (!st.ok()) break;
        for (const auto& t : resp.tasks()) out.push_back(t);
        token = resp.next_page_token();
    } while (!token.empty());
    return out;
}

std::size_t HostileTest::count_measurements() {
    std::size_t n = 0;
    std::string token;
    do {
        v1::ListMeasurementsRequest req;
        req.set_page_size(1000);
        req.set_page_token(token);
        v1::ListMeasurementsResponse resp;
        auto st = env_->ListMeasurements(context(30).get(), req, &resp);
        EXPECT_TRUE(st.ok()) << st.error_message();
        if (!st.ok()) break;
        n += static_cast<std::size_t>(resp.measurements_size());
        token = resp.next_page_token();
    } while (!token.empty());
    return n;
}

v1::Task HostileTest::get_task(std::int64_t id) {
    v1::GetTaskRequest req;
    req.set_id(id);
    v1::Task t;
    auto st = tasks_->GetTask(context().get(), req, &t);
    EXPECT_TRUE(st.ok()) << st.error_message();
    return t;
}

grpc::Status HostileTest::submit(double x, double y, int priority, const std::string& description,
                                 v1::Task* out) {
    v1::SubmitTaskRequest req;
    req.mutable_target()->set_x(x);
    req.mutable_target()->set_y(y);
    req.set_priority(priority);
    req.set_description(description);
    return tasks_->SubmitTask(context().get(), req, out);
}

v1::Task HostileTest::submit_ok(double x, double y) {
    v1::Task t;
    auto st = submit(x, y, 3, "hostile suite", &t);
    EXPECT_TRUE(st.ok()) << st.error_message();
    return t;
}

void HostileTest::cancel_all_pending() {
    for (const auto& t : all_tasks()) {
        if (t.status() != v1::TASK_STATUS_PENDING && t.status() != v1::TASK_STATUS_RUNNING) {
            continue;
        }
        v1::CancelTaskRequest req;
        req.set_id(t.id());
        v1::Task out;
        (void)tasks_->CancelTask(context().get(), req, &out);
    }
}

void HostileTest::expect_grpc_error(const grpc::Status& st, grpc::StatusCode code,
                                    const std::string& part) {
    EXPECT_EQ(st.error_code(), code) << "message: " << st.error_message();
    EXPECT_THAT(st.error_message(), HasSubstr(part));
}

void HostileTest::expect_still_serving() {
    const auto t = submit_ok(kCorridorX, kCorridorY);
    EXPECT_GT(t.id(), 0);
    EXPECT_EQ(get_task(t.id()).id(), t.id());
    auto r = http_get("/v1/tasks/" + std::to_string(t.id()));
    EXPECT_EQ(r.status, 200) << r.raw;
    v1::CancelTaskRequest req;
    req.set_id(t.id());
    v1::Task out;
    EXPECT_TRUE(tasks_->CancelTask(context().get(), req, &out).ok());
}

Reply HostileTest::reply(const httplib::Result& r) {
    Reply out;
    if (!r) {
        ADD_FAILURE() << "HTTP request failed: " << httplib::to_string(r.error());
        return out;
    }
    out.status = r->status;
    out.raw = r->body;
    out.headers = r->headers;
    out.body = json::parse(r->body, nullptr, /*allow_exceptions=*/false);
    return out;
}

Reply HostileTest::http_get(const std::string& path) { return reply(http_->Get(path)); }
Reply HostileTest::http_post(const std::string& path, const std::string& body) {
    return reply(http_->Post(path, body, "application/json"));
}
Reply HostileTest::http_put(const std::string& path, const std::string& body) {
    return reply(http_->Put(path, body, "application/json"));
}

void HostileTest::expect_http_error(const Reply& r, int http_status, const std::string& status,
                                    const std::string& part) {
    EXPECT_EQ(r.status, http_status) << r.raw.substr(0, 400);
    ASSERT_TRUE(r.body.is_object()) << r.raw.substr(0, 400);
    ASSERT_TRUE(r.body.contains("error")) << r.raw.substr(0, 400);
    const auto& e = r.body["error"];
    EXPECT_EQ(e.value("code", 0), http_status) << r.raw.substr(0, 400);
    EXPECT_EQ(e.value("status", ""), status) << r.raw.substr(0, 400);
    ASSERT_TRUE(e.contains("message") && e["message"].is_string()) << r.raw.substr(0, 400);
    EXPECT_THAT(e["message"].get<std::string>(), HasSubstr(part));
    EXPECT_TRUE(e.contains("details") && e["details"].is_array());
}

RawRobot::RawRobot(v1::RobotLink::Stub& stub, std::string id, int timeout_s)
    : id_(std::move(id)), ctx_(context(timeout_s)), stream_(stub.Connect(ctx_.get())) {}

std::uint64_t RawRobot::send(v1::RobotMessage m) {
    m.set_seq(++seq_);
    EXPECT_TRUE(stream_->Write(m));
    return seq_;
}

bool RawRobot::connect(double battery) {
    const auto seq = send(hello_message(id_, battery));
    auto m = next();
    if (!m || !m->has_welcome()) return false;
    return next(seq).has_value();  // the Hello's own Ack follows the Welcome
}

std::optional<v1::ServerMessage> RawRobot::next(std::optional<std::uint64_t> ack_seq) {
    v1::ServerMessage m;
    while (stream_->Read(&m)) {
        if (m.has_ack()) {
            if (ack_seq && m.ack().seq() == *ack_seq) return m;
            continue;
        }
        if (!ack_seq) return m;
    }
    return std::nullopt;
}

std::optional<v1::TaskGoal> RawRobot::request_task(double battery) {
    send(task_request_message(battery));
    auto m = next();
    if (!m || !m->has_goal()) return std::nullopt;
    return m->goal();
}

int RawRobot::count_acks_until(std::uint64_t seq) {
    int ok = 0;
    v1::ServerMessage m;
    while (stream_->Read(&m)) {
        if (!m.has_ack()) continue;
        if (m.ack().ok()) ++ok;
        if (m.ack().seq() == seq) break;
    }
    return ok;
}

grpc::Status RawRobot::finish() {
    stream_->WritesDone();
    v1::ServerMessage m;
    while (stream_->Read(&m)) {
    }
    return stream_->Finish();
}

v1::RobotMessage hello_message(const std::string& id, double battery) {
    v1::RobotMessage m;
    m.mutable_hello()->set_robot_id(id);
    m.mutable_hello()->set_battery(battery);
    m.mutable_hello()->mutable_pose()->set_x(kCorridorX);
    m.mutable_hello()->mutable_pose()->set_y(kCorridorY);
    m.mutable_hello()->set_agent_version("hostile-test");
    return m;
}

v1::RobotMessage task_request_message(double battery) {
    v1::RobotMessage m;
    m.mutable_task_request()->set_battery(battery);
    m.mutable_task_request()->mutable_pose()->set_x(kCorridorX);
    m.mutable_task_request()->mutable_pose()->set_y(kCorridorY);
    return m;
}

v1::RobotMessage result_message(const v1::TaskGoal& goal, std::int64_t token, bool succeeded) {
    v1::RobotMessage m;
    auto* r = m.mutable_result();
    for (auto id : goal.task_ids()) r->add_task_ids(id);
    r->set_type(goal.type());
    r->set_succeeded(succeeded);
    r->set_description(succeeded ? "" : "stuck");
    r->set_attempt_token(token);
    r->set_goals_reached(succeeded ? goal.goals_size() : 0);
    r->set_battery(45.0);
    return m;
}

}  // namespace roomwise::api::testing
