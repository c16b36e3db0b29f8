#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <ctime>
#include <httplib.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "server_env.hpp"

namespace roomwise::api::testing {
namespace {

using json = nlohmann::json;
using ::testing::HasSubstr;

struct Reply {
    int status = 0;
    json body;
    std::string raw;
    httplib::Headers headers;
};

class GatewayTest : public ::testing::Test {
protected:
    void SetUp() override {
        client_ =
            std::make_unique<httplib::Client>("127.0.0.1", ServerEnvironment::get().http_port());
        client_->set_read_timeout(10, 0);
        client_->set_connection_timeout(5, 0);
    }

    static Reply reply(const httplib::Result& r) {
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
    Reply get(const std::string& path) { return reply(client_->Get(path)); }
    Reply post(const std::string& path, const std::string& body) {
        return reply(client_->Post(path, body, "application/json"));
    }
    Reply post(const std::string& path, const json& body) { return post(path, body.dump()); }
    Reply put(const std::string& path, const json& body) {
        return reply(client_->Put(path, body.dump(), "application/json"));
    }

    /// Submits an execute task at (x, y); returns its id.
    std::int64_t submit(double x = 3.0, double y = 4.0, int priority = 3) {
        auto r = post("/v1/tasks", json{{"target", {{"x", x}, {"y", y}}}, {"priority", priority}});
        EXPECT_EQ(r.status, 200) << r.raw;
        return r.body.contains("id") ? std::stoll(r.body["id"].get<std::string>()) : 0;
    }

    /// The error body shape {"error":{"code","message","status","details"}}.
    static void expect_error(const Reply& r, int http_status, const std::string& status,
                             const std::string& message_part = "") {
        EXPECT_EQ(r.status, http_status) << r.raw;
        ASSERT_TRUE(r.body.is_object()) << r.raw;
        ASSERT_TRUE(r.body.contains("error")) << r.raw;
        const auto& e = r.body["error"];
        EXPECT_EQ(e.value("code", 0), http_status) << r.raw;
        EXPECT_EQ(e.value("status", ""), status) << r.raw;
        ASSERT_TRUE(e.contains("message") && e["message"].is_string()) << r.raw;
        EXPECT_THAT(e["message"].get<std::string>(), HasSubstr(message_part));
        EXPECT_TRUE(e.contains("details") && e["details"].is_array()) << r.raw;
    }

    std::unique_ptr<httplib::Client> client_;
};

TEST_F(GatewayTest, TaskRoutesRoundTripAsJson) {
    auto created = post(
        "/v1/tasks",
        json{{"target", {{"x", 3.0}, {"y", 4.0}}}, {"priority", 4}, {"description", "via REST"}});
    ASSERT_EQ(created.status, 200) << created.raw;
    const auto id = created.body["id"].get<std::string>();  // int64 is a JSON string
    EXPECT_EQ(created.body["status"], "TASK_STATUS_PENDING");
    EXPECT_EQ(created.body["type"], "TASK_TYPE_EXECUTE");
    EXPECT_EQ(created.body["roomId"], 1);
    EXPECT_EQ(created.body["priority"], 4);
    EXPECT_EQ(created.body["description"], "via REST");

    auto got = get("/v1/tasks/" + id);
    ASSERT_EQ(got.status, 200) << got.raw;
    EXPECT_EQ(got.body["id"], id);
    EXPECT_EQ(got.body["target"]["x"], 3.0);

    auto page = get("/v1/tasks?pageSize=2");
    ASSERT_EQ(page.status, 200) << page.raw;
    EXPECT_LE(page.body["tasks"].size(), 2u);
    EXPECT_TRUE(page.body.contains("nextPageToken"));

    auto since = get("/v1/tasks?createdAfter=2020-01-01T00:00:00Z&pageSize=1000");
    ASSERT_EQ(since.status, 200) << since.raw;
    EXPECT_FALSE(since.body["tasks"].empty());
    auto future = get("/v1/tasks?createdAfter=2999-01-01T00:00:00Z");
    ASSERT_EQ(future.status, 200) << future.raw;
    EXPECT_TRUE(future.body["tasks"].empty());

    auto filtered = get("/v1/tasks?pageSize=50&status=TASK_STATUS_PENDING&type=TASK_TYPE_EXECUTE");
    ASSERT_EQ(filtered.status, 200) << filtered.raw;
    for (const auto& t : filtered.body["tasks"]) EXPECT_EQ(t["status"], "TASK_STATUS_PENDING");

    auto chain =
        post("/v1/tasks:chain",
             json{{"points", json::array({{{"x", 3.0}, {"y", 4.0}}, {{"x", 9.0}, {"y", 4.0}}})},
                  {"priority", 2}});
    ASSERT_EQ(chain.status, 200) << chain.raw;
    ASSERT_EQ(chain.body["tasks"].size(), 2u);
    EXPECT_EQ(chain.body["tasks"][1]["dependency"], chain.body["tasks"][0]["id"]);
    EXPECT_EQ(chain.body["tasks"][1]["roomId"], 2);

    auto canceled = post("/v1/tasks/" + id + ":cancel", json{{"reason", "test"}});
    ASSERT_EQ(canceled.status, 200) << canceled.raw;
    EXPECT_EQ(canceled.body["status"], "TASK_STATUS_CANCELED");
}

TEST_F(GatewayTest, EnvironmentRoutesRoundTripAsJson) {
    auto rooms = get("/v1/rooms");
    ASSERT_EQ(rooms.status, 200) << rooms.raw;
    EXPECT_EQ(rooms.body["rooms"].size(), 16u);
    auto doors = get("/v1/doors");
    ASSERT_EQ(doors.status, 200) << doors.raw;
    EXPECT_EQ(doors.body["doors"].size(), 16u);
    auto ops = get("/v1/open-possibilities?weekday=2&doorId=4");
    ASSERT_EQ(ops.status, 200) << ops.raw;
    ASSERT_EQ(ops.body["possibilities"].size(), 24u);
    EXPECT_EQ(ops.body["possibilities"][0]["doorId"], 4);
    EXPECT_EQ(ops.body["possibilities"][0]["weekday"], 2);
    auto all_ops = get("/v1/open-possibilities");
    ASSERT_EQ(all_ops.status, 200);
    EXPECT_EQ(all_ops.body["possibilities"].size(), 16u * 7u * 24u);
    auto meas = get("/v1/measurements?pageSize=5");
    ASSERT_EQ(meas.status, 200) << meas.raw;
    EXPECT_TRUE(meas.body["measurements"].is_array());
    auto imported = post("/v1/measurements:import",
                         json{{"source", "gateway-test-log"},
                              {"readings", json::array({{{"id", "1"},
                                                         {"doorId", 4},
                                                         {"measuredAt", "2026-01-05T09:30:00Z"},
                                                         {"open", true}}})}});
    ASSERT_EQ(imported.status, 200) << imported.raw;
    EXPECT_TRUE(imported.body.value("stored", 0) + imported.body.value("duplicates", 0) == 1)
        << imported.raw;
    expect_error(post("/v1/measurements:import", json{{"source", "x"}}), 400, "INVALID_ARGUMENT",
                 "readings");
    // A fixed door sensor's live reading (a minute ago), then the same again: stored once.
    const std::time_t minute_ago = std::time(nullptr) - 60;
    std::tm utc{};
    gmtime_r(&minute_ago, &utc);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", &utc);
    const json report{{"sensor", "gateway-test-contacts"},
                      {"readings", json::array({{{"id", "4@1"},
                                                 {"doorId", 4},
                                                 {"measuredAt", stamp},
                                                 {"open", false}}})}};
    auto reported = post("/v1/door-states:report", report);
    ASSERT_EQ(reported.status, 200) << reported.raw;
    EXPECT_EQ(reported.body.value("stored", 0), 1) << reported.raw;
    auto again = post("/v1/door-states:report", report);
    ASSERT_EQ(again.status, 200) << again.raw;
    EXPECT_EQ(again.body.value("duplicates", 0), 1) << again.raw;
    expect_error(post("/v1/door-states:report",
                      json{{"sensor", "a:b"}, {"readings", report["readings"]}}),
                 400, "INVALID_ARGUMENT", "sensor");
    auto stations = get("/v1/charging-stations");
    ASSERT_EQ(stations.status, 200) << stations.raw;
    EXPECT_EQ(stations.body["stations"].size(), 3u);
    auto updated = post("/v1/charging-stations/2:update",
                        json{{"status", "STATION_STATUS_FREE"}, {"batteryLevel", 0}});
    ASSERT_EQ(updated.status, 200) << updated.raw;
    EXPECT_EQ(updated.body["id"], 2);
    EXPECT_EQ(updated.body["status"], "STATION_STATUS_FREE");
    auto robots = get("/v1/robots");
    ASSERT_EQ(robots.status, 200) << robots.raw;
    EXPECT_TRUE(robots.body["robots"].is_array());
    auto clock = get("/v1/clock");
    ASSERT_EQ(clock.status, 200) << clock.raw;
    EXPECT_EQ(clock.body["speed"], 1.0);
    auto building = get("/v1/building");
    ASSERT_EQ(building.status, 200);
    EXPECT_EQ(building.body["name"], "Default office");
    std::int64_t cells = 0;
    const auto& rle = building.body["occupancyRle"];
    for (std::size_t i = 1; i < rle.size(); i += 2) cells += rle[i].get<std::int64_t>();
    EXPECT_EQ(cells, building.body["width"].get<std::int64_t>() *
                         building.body["height"].get<std::int64_t>());
}

TEST_F(GatewayTest, WeightsGetAndPutRoundTrip) {
    auto original = get("/v1/weights");
    ASSERT_EQ(original.status, 200) << original.raw;
    ASSERT_TRUE(original.body.contains("execute")) << original.raw;
    json changed = original.body;
    changed["station"]["time"] = 2.5;
    auto put_reply = put("/v1/weights", changed);
    ASSERT_EQ(put_reply.status, 200) << put_reply.raw;
    EXPECT_EQ(put_reply.body, changed);
    EXPECT_EQ(get("/v1/weights").body, changed);

    json bad = original.body;
    bad["execute"]["waiting"] = -2;
    expect_error(put("/v1/weights", bad), 400, "INVALID_ARGUMENT", "execute.waiting");

    ASSERT_EQ(put("/v1/weights", original.body).status, 200);
}

TEST_F(GatewayTest, ErrorTable) {
    // gRPC INVALID_ARGUMENT -> 400.
    expect_error(post("/v1/tasks", json{{"target", {{"x", 3.0}, {"y", 4.0}}}, {"priority", 7}}),
                 400, "INVALID_ARGUMENT", "got 7");
    // NOT_FOUND -> 404, both from the service and for a path id that is no number.
    expect_error(get("/v1/tasks/99999999"), 404, "NOT_FOUND", "99999999");
    expect_error(get("/v1/tasks/abc"), 404, "NOT_FOUND");
    // FAILED_PRECONDITION -> 400 (cancel twice).
    const auto id = std::to_string(submit());
    ASSERT_EQ(post("/v1/tasks/" + id + ":cancel", json::object()).status, 200);
    expect_error(post("/v1/tasks/" + id + ":cancel", json::object()), 400, "FAILED_PRECONDITION");
    // Unknown JSON field, named.
    expect_error(
        post("/v1/tasks",
             json{{"target", {{"x", 3.0}, {"y", 4.0}}}, {"priority", 3}, {"bogusField", 1}}),
        400, "INVALID_ARGUMENT", "bogusField");
    // Wrong JSON type.
    expect_error(
        post("/v1/tasks", json{{"target", {{"x", 3.0}, {"y", 4.0}}}, {"priority", "high"}}), 400,
        "INVALID_ARGUMENT");
    // Not JSON at all.
    expect_error(post("/v1/tasks", std::string("{not json")), 400, "INVALID_ARGUMENT");
    // Unknown query parameter, named.
    expect_error(get("/v1/rooms?colour=red"), 400, "INVALID_ARGUMENT", "colour");
    expect_error(get("/v1/tasks?pageSize=two"), 400, "INVALID_ARGUMENT", "two");
    // Body over 1 MiB.
    const std::string big = R"({"description":")" + std::string((1 << 20) + 16, 'x') + R"("})";
    expect_error(post("/v1/tasks", big), 413, "RESOURCE_EXHAUSTED");
    // Far over the limit: cut by the HTTP server itself, still a JSON error.
    const std::string huge(9u << 20, ' ');
    expect_error(post("/v1/tasks", huge), 413, "RESOURCE_EXHAUSTED");
    // An enum value that does not exist, and a timestamp that is none.
    expect_error(get("/v1/tasks?status=TASK_STATUS_BOGUS"), 400, "INVALID_ARGUMENT",
                 "TASK_STATUS_BOGUS");
    expect_error(get("/v1/tasks?createdAfter=yesterday"), 400, "INVALID_ARGUMENT", "yesterday");
    // Weekday 9 from the service.
    expect_error(get("/v1/open-possibilities?weekday=9"), 400, "INVALID_ARGUMENT", "got 9");
    // Wrong method on a known path.
    auto wrong = reply(client_->Delete("/v1/rooms"));
    expect_error(wrong, 405, "UNIMPLEMENTED");
    EXPECT_EQ(wrong.headers.count("Allow"), 1u);
    if (wrong.headers.count("Allow") == 1) {
        EXPECT_EQ(wrong.headers.find("Allow")->second, "GET");
    }
    // OPTIONS is a wrong method too (issue 14: it answered 404).
    auto options = reply(client_->Options("/v1/tasks"));
    expect_error(options, 405, "UNIMPLEMENTED");
    ASSERT_EQ(options.headers.count("Allow"), 1u);
    EXPECT_EQ(options.headers.find("Allow")->second, "GET, POST");
    // A path that is no route.
    expect_error(get("/v1/nothing-here"), 404, "NOT_FOUND");
}

// Issue 14: httplib cut a query value at its second '=', so "robotId=zzz=r1" filtered as r1 and
// a page token of "=====" read as no token (the first page).
TEST_F(GatewayTest, AQueryValueIsEverythingAfterTheFirstEquals) {
    auto robot = get("/v1/tasks?robotId=zzz%3Dr1");
    ASSERT_EQ(robot.status, 200) << robot.raw;
    auto raw = get("/v1/tasks?robotId=zzz=r1");
    ASSERT_EQ(raw.status, 200) << raw.raw;
    EXPECT_EQ(raw.body, robot.body);  // both filter by "zzz=r1": nothing
    EXPECT_TRUE(!raw.body.contains("tasks") || raw.body["tasks"].empty()) << raw.raw;
    expect_error(get("/v1/tasks?pageToken====="), 400, "INVALID_ARGUMENT", "====");
    expect_error(get("/v1/tasks?pageToken=garbage="), 400, "INVALID_ARGUMENT", "garbage=");
    expect_error(get("/v1/measurements?pageToken=bTE6MQ=="), 400, "INVALID_ARGUMENT");
    expect_error(get("/v1/tasks?robotId=%zz"), 400, "INVALID_ARGUMENT", "malformed query");
    // A token the server wrote still pages.
    submit();
    submit();
    auto first = get("/v1/tasks?pageSize=1");
    ASSERT_EQ(first.status, 200);
    ASSERT_TRUE(first.body.contains("nextPageToken")) << first.raw;
    EXPECT_EQ(get("/v1/tasks?pageSize=1&pageToken=" +
                  first.body["nextPageToken"].get<std::string>())
                  .status,
              200);
}

TEST_F(GatewayTest, OpenApiListsEveryRoute) {
    auto doc = get("/openapi.json");
    ASSERT_EQ(doc.status, 200);
    ASSERT_TRUE(doc.body.is_object()) << "not JSON: " << doc.raw.substr(0, 200);
    ASSERT_TRUE(doc.body.contains("paths"));
    const auto& paths = doc.body["paths"];
    const std::vector<std::pair<std::string, std::string>> routes = {
        {"/v1/tasks", "post"},
        {"/v1/tasks", "get"},
        {"/v1/tasks:chain", "post"},
        {"/v1/tasks/{id}", "get"},
        {"/v1/tasks/{id}:cancel", "post"},
        {"/v1/rooms", "get"},
        {"/v1/doors", "get"},
        {"/v1/open-possibilities", "get"},
        {"/v1/door-predictions", "get"},
        {"/v1/measurements", "get"},
        {"/v1/measurements:import", "post"},
        {"/v1/door-states:report", "post"},
        {"/v1/charging-stations", "get"},
        {"/v1/charging-stations/{id}:update", "post"},
        {"/v1/robots", "get"},
        {"/v1/clock", "get"},
        {"/v1/building", "get"},
        {"/v1/weights", "get"},
        {"/v1/weights", "put"},
    };
    for (const auto& [path, verb] : routes) {
        EXPECT_TRUE(paths.contains(path) && paths[path].contains(verb)) << verb << " " << path;
    }
    std::size_t operations = 0;
    for (const auto& [path, ops] : paths.items()) operations += ops.size();
    EXPECT_EQ(operations, routes.size());
    // The robot's factsheet is in the schema of GET /v1/robots, by its JSON names.
    const auto& schemas = doc.body["components"]["schemas"];
    ASSERT_TRUE(schemas.contains("roomwise.v1.Robot"));
    EXPECT_EQ(schemas["roomwise.v1.Robot"]["properties"]["factsheet"]["$ref"],
              "#/components/schemas/roomwise.v1.RobotFactsheet");
    const auto& factsheet = schemas["roomwise.v1.RobotFactsheet"]["properties"];
    for (const char* field : {"manufacturer", "serialNumber", "agvKinematic", "maxSpeedMps",
                              "supportedActions", "receivedAt"}) {
        EXPECT_TRUE(factsheet.contains(field)) << field;
    }
}

TEST_F(GatewayTest, HealthAndMetrics) {
    EXPECT_EQ(get("/livez").status, 200);
    // Readiness is set by the housekeeping loop shortly after start.
    int ready = 0;
    for (int i = 0; i < 50 && ready != 200; ++i) {
        ready = get("/readyz").status;
        if (ready != 200) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    EXPECT_EQ(ready, 200);
    auto metrics = client_->Get("/metrics");
    ASSERT_TRUE(metrics);
    EXPECT_EQ(metrics->status, 200);
    EXPECT_THAT(metrics->body, HasSubstr("roomwise_connected_robots"));
}

/// RFC 3339 of Unix seconds `s` (UTC), as the proto3 JSON mapping writes a Timestamp.
std::string rfc3339(std::time_t s) {
    std::tm tm{};
    gmtime_r(&s, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

TEST_F(GatewayTest, DeadlinesOverJsonAndTheirMissesOnMetrics) {
    const auto in_an_hour = std::time(nullptr) + 3600;
    auto r = post("/v1/tasks", json{{"target", {{"x", 3.0}, {"y", 4.0}}},
                                    {"priority", 3},
                                    {"deadline", rfc3339(in_an_hour)}});
    ASSERT_EQ(r.status, 200) << r.raw;
    EXPECT_EQ(r.body.value("deadline", ""), rfc3339(in_an_hour));
    const auto id = r.body["id"].get<std::string>();
    auto got = get("/v1/tasks/" + id);
    EXPECT_EQ(got.body.value("deadline", ""), rfc3339(in_an_hour)) << got.raw;
    EXPECT_FALSE(got.body.contains("plan")) << got.raw;  // the thesis policy plans nothing

    auto chain = post("/v1/tasks:chain", json{{"points", {{{"x", 2.0}, {"y", 4.0}}, {{"x", 4.0}, {"y", 4.0}}}},
                                              {"priority", 2},
                                              {"deadline", rfc3339(in_an_hour)}});
    ASSERT_EQ(chain.status, 200) << chain.raw;
    for (const auto& t : chain.body["tasks"]) EXPECT_EQ(t.value("deadline", ""), rfc3339(in_an_hour));

    expect_error(post("/v1/tasks", json{{"target", {{"x", 3.0}, {"y", 4.0}}},
                                        {"priority", 3},
                                        {"deadline", rfc3339(std::time(nullptr) - 60)}}),
                 400, "INVALID_ARGUMENT", "deadline");
    expect_error(post("/v1/tasks", json{{"target", {{"x", 3.0}, {"y", 4.0}}},
                                        {"priority", 3},
                                        {"deadline", "next tuesday"}}),
                 400, "INVALID_ARGUMENT", "deadline");

    // A task whose deadline passes while it is pending is a miss on /metrics.
    const auto misses = [&] {
        const auto m = client_->Get("/metrics");
        EXPECT_TRUE(m);
        const std::string key = "\nroomwise_task_deadline_misses_total ";
        const auto at = m ? m->body.find(key) : std::string::npos;
        EXPECT_NE(at, std::string::npos) << (m ? m->body : "");
        return at == std::string::npos ? -1.0 : std::stod(m->body.substr(at + key.size()));
    };
    const double before = misses();
    const auto soon = std::time(nullptr) + 2;
    ASSERT_EQ(post("/v1/tasks", json{{"target", {{"x", 3.0}, {"y", 4.0}}},
                                     {"priority", 3},
                                     {"deadline", rfc3339(soon)}})
                  .status,
              200);
    std::this_thread::sleep_for(std::chrono::seconds(soon - std::time(nullptr) + 1));
    EXPECT_GE(misses(), before + 1);
}

TEST_F(GatewayTest, PaginationSeesEachTaskOnceWhileTasksAreAdded) {
    std::set<std::int64_t> before;
    for (int i = 0; i < 6; ++i) before.insert(submit(9.0, 15.0));
    std::set<std::int64_t> seen;
    std::string token;
    int pages = 0;
    do {
        auto page = get("/v1/tasks?pageSize=3" + (token.empty() ? "" : "&pageToken=" + token));
        ASSERT_EQ(page.status, 200) << page.raw;
        for (const auto& t : page.body["tasks"]) {
            const auto id = std::stoll(t["id"].get<std::string>());
            EXPECT_TRUE(seen.insert(id).second) << "task " << id << " seen twice";
        }
        token = page.body.value("nextPageToken", "");
        if (pages < 4) submit(15.0, 15.0);  // new tasks between pages
        ASSERT_LT(++pages, 10000);
    } while (!token.empty());
    for (auto id : before) EXPECT_TRUE(seen.contains(id)) << "task " << id << " never seen";
}

}  // namespace
}  // namespace roomwise::api::testing
