// Hostile input to the task API, over gRPC and over the REST gateway.
#include <cmath>
#include <limits>

#include "hostile_fixture.hpp"

namespace roomwise::api::testing {
namespace {

using Code = grpc::StatusCode;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string task_json(double x, double y, int priority, const std::string& description = "") {
    json j{{"target", {{"x", x}, {"y", y}}}, {"priority", priority}};
    if (!description.empty()) j["description"] = description;
    return j.dump();
}

using HostileTaskTest = HostileTest;

TEST_F(HostileTaskTest, InjectionStringsAreStoredVerbatimAsData) {
    const auto before = count_tasks();
    for (const auto& s : injection_strings()) {
        v1::Task t;
        auto st = submit(kRoom1X, kRoom1Y, 3, s, &t);
        ASSERT_TRUE(st.ok()) << s << ": " << st.error_message();
        EXPECT_EQ(get_task(t.id()).description(), s);
        // The same over HTTP; the JSON answer carries the string unchanged.
        auto r = http_post("/v1/tasks", task_json(kRoom1X, kRoom1Y, 3, s));
        ASSERT_EQ(r.status, 200) << r.raw;
        EXPECT_EQ(r.body.value("description", ""), s);
    }
    // Nothing was executed: the table is there and holds exactly the new rows.
    EXPECT_EQ(count_tasks(), before + 2 * injection_strings().size());
    expect_still_serving();
}

TEST_F(HostileTaskTest, NulBytesInTextAreInvalidAndNothingIsStored) {
    // PostgreSQL text cannot hold NUL; libpq would cut the string there and store the rest.
    const auto before = count_tasks();
    v1::Task t;
    expect_grpc_error(submit(kRoom1X, kRoom1Y, 3, std::string("before\0after", 12), &t),
                      Code::INVALID_ARGUMENT, "description");
    v1::SubmitChainRequest chain;
    chain.add_points()->set_x(kRoom1X);
    chain.mutable_points(0)->set_y(kRoom1Y);
    chain.set_priority(3);
    chain.set_description(std::string("\0", 1));
    v1::SubmitChainResponse resp;
    expect_grpc_error(tasks_->SubmitChain(context().get(), chain, &resp), Code::INVALID_ARGUMENT,
                      "description");
    expect_http_error(http_post("/v1/tasks", R"({"target":{"x":3,"y":4},"priority":3,)"
                                             R"("description":"a\u0000b"})"),
                      400, "INVALID_ARGUMENT", "description");
    // A cancel reason is not stored, but it is sent to the robot: same rule.
    const auto victim = submit_ok();
    v1::CancelTaskRequest cancel;
    cancel.set_id(victim.id());
    cancel.set_reason(std::string("x\0y", 3));
    v1::Task out;
    expect_grpc_error(tasks_->CancelTask(context().get(), cancel, &out), Code::INVALID_ARGUMENT,
                      "reason");
    EXPECT_EQ(get_task(victim.id()).status(), v1::TASK_STATUS_PENDING);
    EXPECT_EQ(count_tasks(), before + 1);
    expect_still_serving();
}

TEST_F(HostileTaskTest, InvalidUtf8IsRejectedBeforeAnythingIsStored) {
    const auto before = count_tasks();
    const std::string bad = "caf\xc3(\xff\xfe";
    // gRPC: proto3 strings must be UTF-8. The server's protobuf parser refuses the request
    // before any handler runs; gRPC answers INTERNAL for that (see docs/reliability.md).
    v1::Task t;
    auto st = submit(kRoom1X, kRoom1Y, 3, bad, &t);
    EXPECT_FALSE(st.ok());
    EXPECT_TRUE(st.error_code() == Code::INTERNAL || st.error_code() == Code::INVALID_ARGUMENT)
        << st.error_code() << " " << st.error_message();
    // HTTP: the JSON parser refuses it with a 400 and the error body stays valid JSON.
    const std::string body =
        std::string(R"({"target":{"x":3,"y":4},"priority":3,"description":")") + bad + "\"}";
    expect_http_error(http_post("/v1/tasks", body), 400, "INVALID_ARGUMENT", "JSON");
    expect_http_error(http_get("/v1/tasks?robotId=%FF%FE"), 400, "INVALID_ARGUMENT", "UTF-8");
    EXPECT_EQ(count_tasks(), before);
    expect_still_serving();
}

TEST_F(HostileTaskTest, OneMegabyteStringsAreInvalid) {
    const auto before = count_tasks();
    const std::string mb(1 << 20, 'x');
    v1::Task t;
    expect_grpc_error(submit(kRoom1X, kRoom1Y, 3, mb, &t), Code::INVALID_ARGUMENT,
                      "description is 1048576 bytes");
    v1::ListTasksRequest list;
    list.set_robot_id(mb);
    v1::ListTasksResponse resp;
    expect_grpc_error(tasks_->ListTasks(context().get(), list, &resp), Code::INVALID_ARGUMENT,
                      "robot_id");
    list.clear_robot_id();
    list.set_page_token(mb);
    auto st = tasks_->ListTasks(context().get(), list, &resp);
    expect_grpc_error(st, Code::INVALID_ARGUMENT, "page_token");
    EXPECT_LT(st.error_message().size(), 1000u) << "the error must not echo a megabyte";
    // Over HTTP a body over 1 MiB is cut by the gateway.
    expect_http_error(http_post("/v1/tasks", task_json(kRoom1X, kRoom1Y, 3, mb)), 413,
                      "RESOURCE_EXHAUSTED", "exceeds");
    // Just under the body limit reaches the service, which names the field.
    expect_http_error(
        http_post("/v1/tasks", task_json(kRoom1X, kRoom1Y, 3, std::string(1000000, 'y'))), 400,
        "INVALID_ARGUMENT", "description");
    EXPECT_EQ(count_tasks(), before);
    expect_still_serving();
}

TEST_F(HostileTaskTest, NonFiniteAndHugeCoordinatesAreInvalid) {
    const auto before = count_tasks();
    const std::pair<double, double> points[] = {
        {kNaN, kRoom1Y}, {kRoom1X, kNaN},        {kInf, kRoom1Y},   {-kInf, kRoom1Y},
        {kRoom1X, kInf}, {1e308, kRoom1Y},       {kRoom1X, -1e308}, {-1e308, 1e308},
        {1e15, 1e15},    {kRoom1X, 5e-324 - 1.0}};
    for (const auto& [x, y] : points) {
        v1::Task t;
        expect_grpc_error(submit(x, y, 3, "", &t), Code::INVALID_ARGUMENT, "target");
        // A chain with one bad point among good ones stores none of them.
        v1::SubmitChainRequest chain;
        for (const auto& [px, py] :
             {std::pair{kRoom1X, kRoom1Y}, std::pair{x, y}, std::pair{kRoom2X, kRoom2Y}}) {
            auto* p = chain.add_points();
            p->set_x(px);
            p->set_y(py);
        }
        chain.set_priority(3);
        v1::SubmitChainResponse resp;
        expect_grpc_error(tasks_->SubmitChain(context().get(), chain, &resp),
                          Code::INVALID_ARGUMENT, "points[1]");
    }
    // proto3 JSON spells non-finite doubles as strings; 1e999 is no double at all.
    for (const std::string x : {R"("NaN")", R"("Infinity")", R"("-Infinity")", "1e308", "-1e308"}) {
        expect_http_error(
            http_post("/v1/tasks", R"({"target":{"x":)" + x + R"(,"y":4},"priority":3})"), 400,
            "INVALID_ARGUMENT", "target");
    }
    expect_http_error(http_post("/v1/tasks", R"({"target":{"x":1e999,"y":4},"priority":3})"), 400,
                      "INVALID_ARGUMENT", "JSON");
    expect_http_error(http_post("/v1/tasks:chain",
                                R"({"points":[{"x":3,"y":4},{"x":"NaN","y":4}],"priority":3})"),
                      400, "INVALID_ARGUMENT", "points[1]");
    EXPECT_EQ(count_tasks(), before);
    expect_still_serving();
}

TEST_F(HostileTaskTest, PrioritiesOutOfRangeAreInvalid) {
    const auto before = count_tasks();
    for (int p :
         {std::numeric_limits<int>::min(), -1, 0, 1, 5, 100, std::numeric_limits<int>::max()}) {
        v1::Task t;
        expect_grpc_error(submit(kRoom1X, kRoom1Y, p, "", &t), Code::INVALID_ARGUMENT,
                          "got " + std::to_string(p));
        expect_http_error(http_post("/v1/tasks", task_json(kRoom1X, kRoom1Y, p)), 400,
                          "INVALID_ARGUMENT", "priority");
    }
    // Wrong JSON types and numbers beyond int32.
    for (const std::string p :
         {"3.5", R"("high")", "1e20", "99999999999", "true", "[3]", "{}", "null"}) {
        auto r = http_post("/v1/tasks", R"({"target":{"x":3,"y":4},"priority":)" + p + "}");
        expect_http_error(r, 400, "INVALID_ARGUMENT", "");
    }
    EXPECT_EQ(count_tasks(), before);
    expect_still_serving();
}

TEST_F(HostileTaskTest, UnknownAndMalformedTaskIds) {
    const auto before = count_tasks();
    for (std::int64_t id :
         {std::int64_t{0}, std::int64_t{-1}, std::int64_t{987654321},
          std::numeric_limits<std::int64_t>::max(), std::numeric_limits<std::int64_t>::min()}) {
        v1::GetTaskRequest get;
        get.set_id(id);
        v1::Task t;
        expect_grpc_error(tasks_->GetTask(context().get(), get, &t), Code::NOT_FOUND,
                          std::to_string(id));
        v1::CancelTaskRequest cancel;
        cancel.set_id(id);
        expect_grpc_error(tasks_->CancelTask(context().get(), cancel, &t), Code::NOT_FOUND,
                          std::to_string(id));
        expect_http_error(http_get("/v1/tasks/" + std::to_string(id)), 404, "NOT_FOUND",
                          std::to_string(id));
    }
    // A path id that is no int64: 404 naming the value, never a 500.
    for (const std::string id : {"abc", "1.5", "99999999999999999999",
                                 "%27%3B%20DROP%20TABLE%20tasks%3B--", "1%00", "0x10", "%20"}) {
        expect_http_error(http_get("/v1/tasks/" + id), 404, "NOT_FOUND", "");
        expect_http_error(http_post("/v1/tasks/" + id + ":cancel", "{}"), 404, "NOT_FOUND", "");
    }
    // Dependencies: unknown, negative, and on a task that is no execute task.
    v1::SubmitTaskRequest req;
    req.mutable_target()->set_x(kRoom1X);
    req.mutable_target()->set_y(kRoom1Y);
    req.set_priority(3);
    req.set_dependency(std::numeric_limits<std::int64_t>::max());
    v1::Task t;
    expect_grpc_error(tasks_->SubmitTask(context().get(), req, &t), Code::NOT_FOUND,
                      "dependency task");
    req.set_dependency(-5);
    expect_grpc_error(tasks_->SubmitTask(context().get(), req, &t), Code::INVALID_ARGUMENT, "-5");
    EXPECT_EQ(count_tasks(), before);
    expect_still_serving();
}

TEST_F(HostileTaskTest, ClientsCannotChooseTaskIdsOrFieldsTheServerOwns) {
    const auto before = count_tasks();
    // The submit messages have no id, status or robot: JSON naming them is an unknown field.
    for (const std::string field : {R"("id":"5")", R"("status":"TASK_STATUS_RUNNING")",
                                    R"("robotId":"robot-1")", R"("attempts":0)"}) {
        expect_http_error(
            http_post("/v1/tasks", R"({"target":{"x":3,"y":4},"priority":3,)" + field + "}"), 400,
            "INVALID_ARGUMENT", "");
    }
    // Two submissions of the same body are two tasks with server-chosen ids, never a merge.
    auto a = http_post("/v1/tasks", task_json(kRoom1X, kRoom1Y, 3, "twice"));
    auto b = http_post("/v1/tasks", task_json(kRoom1X, kRoom1Y, 3, "twice"));
    ASSERT_EQ(a.status, 200);
    ASSERT_EQ(b.status, 200);
    EXPECT_NE(a.body["id"], b.body["id"]);
    // Cancel twice: the second is FAILED_PRECONDITION and changes nothing.
    const auto id = a.body["id"].get<std::string>();
    ASSERT_EQ(http_post("/v1/tasks/" + id + ":cancel", "{}").status, 200);
    expect_http_error(http_post("/v1/tasks/" + id + ":cancel", "{}"), 400, "FAILED_PRECONDITION",
                      id);
    // A body id different from the path id: the path wins (the body cannot retarget a cancel).
    const auto other = b.body["id"].get<std::string>();
    expect_http_error(http_post("/v1/tasks/" + id + ":cancel", R"({"id":")" + other + R"("})"), 400,
                      "FAILED_PRECONDITION", id);
    EXPECT_EQ(get_task(std::stoll(other)).status(), v1::TASK_STATUS_PENDING);
    EXPECT_EQ(count_tasks(), before + 2);
    expect_still_serving();
}

TEST_F(HostileTaskTest, ListFiltersAndPageTokensAreValidated) {
    const auto before = count_tasks();
    v1::ListTasksResponse resp;
    // Injection strings as a robot filter are data: no robot has that id.
    for (const auto& s : injection_strings()) {
        v1::ListTasksRequest req;
        req.set_robot_id(s);
        auto st = tasks_->ListTasks(context().get(), req, &resp);
        if (s.find_first_of("\n\r\t") != std::string::npos) {  // no robot id has control characters
            expect_grpc_error(st, Code::INVALID_ARGUMENT, "robot_id must not contain control");
            continue;
        }
        ASSERT_TRUE(st.ok()) << s << ": " << st.error_message();
        EXPECT_EQ(resp.tasks_size(), 0);
        auto r = http_get("/v1/tasks?robotId=" + httplib::detail::encode_query_param(s));
        ASSERT_EQ(r.status, 200) << r.raw;
        EXPECT_EQ(r.body["tasks"].size(), 0u);
    }
    // Enum values that do not exist.
    {
        v1::ListTasksRequest req;
        req.set_status(static_cast<v1::TaskStatus>(99));
        expect_grpc_error(tasks_->ListTasks(context().get(), req, &resp), Code::INVALID_ARGUMENT,
                          "99");
        req.clear_status();
        req.set_type(static_cast<v1::TaskType>(-7));
        expect_grpc_error(tasks_->ListTasks(context().get(), req, &resp), Code::INVALID_ARGUMENT,
                          "-7");
        req.clear_type();
        req.set_page_size(-1);
        expect_grpc_error(tasks_->ListTasks(context().get(), req, &resp), Code::INVALID_ARGUMENT,
                          "page_size");
        req.set_page_size(std::numeric_limits<int>::max());  // capped, not an error
        EXPECT_TRUE(tasks_->ListTasks(context().get(), req, &resp).ok());
        req.clear_page_size();
        req.mutable_created_after()->set_seconds(std::numeric_limits<std::int64_t>::max());
        expect_grpc_error(tasks_->ListTasks(context().get(), req, &resp), Code::INVALID_ARGUMENT,
                          "created_after");
        req.clear_created_after();
        req.mutable_created_before()->set_nanos(-1);
        expect_grpc_error(tasks_->ListTasks(context().get(), req, &resp), Code::INVALID_ARGUMENT,
                          "created_before");
    }
    // Page tokens: garbage, injection, base64 of a wrong payload, a NUL, a forged huge id.
    for (const std::string& tok :
         {std::string("not-a-token"), std::string("'; DROP TABLE tasks; --"), std::string("dDE6"),
          std::string("dDE6YWJjOmRlZg"), std::string("\0\0\0", 3), std::string("====")}) {
        v1::ListTasksRequest req;
        req.set_page_token(tok);
        expect_grpc_error(tasks_->ListTasks(context().get(), req, &resp), Code::INVALID_ARGUMENT,
                          "page_token");
    }
    for (const std::string q :
         {"status=TASK_STATUS_BOGUS", "status=99", "type=%27", "pageSize=abc", "pageSize=1e3",
          "pageSize=-1", "pageSize=99999999999", "pageToken=%27%3B%20DROP%20TABLE%20tasks%3B--",
          "createdAfter=yesterday", "createdAfter=9999-99-99T00:00:00Z", "colour=red",
          "page_size=1&page_size=x", "robotId=a%00b"}) {
        expect_http_error(http_get("/v1/tasks?" + q), 400, "INVALID_ARGUMENT", "");
    }
    EXPECT_EQ(count_tasks(), before);
    expect_still_serving();
}

}  // namespace
}  // namespace roomwise::api::testing
