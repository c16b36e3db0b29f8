#include "app/dashboard_snapshot.hpp"

#include <google/protobuf/util/json_util.h>

#include <deque>
#include <map>

#include "api/convert.hpp"
#include "api/environment_service.hpp"

namespace roomwise::app {

std::string to_json(const v1::DashboardSnapshot& snapshot) {
    google::protobuf::util::JsonPrintOptions print;
    print.always_print_primitive_fields = true;
    std::string json;
    (void)google::protobuf::util::MessageToJsonString(snapshot, &json, print);
    return json;
}

DashboardFeed::DashboardFeed(db::EnvironmentRepository& env, db::TaskRepository& tasks,
                             const domain::Clock& clock, double speed,
                             std::function<std::size_t()> open_streams,
                             const services::PlanBoard* plans)
    : env_(env), tasks_(tasks), clock_(clock), speed_(speed),
      open_streams_(std::move(open_streams)), plans_(plans) {}

std::string DashboardFeed::json() {
    std::lock_guard lock(mu_);
    if (json_.empty()) json_ = to_json(build(watermark_));
    return json_;
}

void DashboardFeed::refresh() {
    try {
        auto watermark = [&] {
            std::lock_guard lock(mu_);
            return watermark_;
        }();
        auto json = to_json(build(watermark));
        std::lock_guard lock(mu_);
        json_ = std::move(json);
        watermark_ = watermark;
    } catch (...) {
        // database away: streams keep the last snapshot; readiness reports it
    }
}

v1::DashboardSnapshot DashboardFeed::build(std::optional<domain::Timestamp>& watermark) {
    v1::DashboardSnapshot s;
    api::to_proto(clock_.now(), s.mutable_clock());
    s.set_speed(speed_);

    for (const auto& r : env_.list_robots()) api::to_proto(r, s.add_robots());
    for (const auto& d : env_.list_doors()) api::to_proto(d, s.add_doors());
    for (const auto& st : env_.list_stations()) api::to_proto(st, s.add_stations());

    // Running tasks give each robot its current goal.
    auto* running = s.mutable_running_tasks();
    db::TaskFilter running_filter;
    running_filter.status = domain::TaskStatus::kRunning;
    if (auto page = tasks_.list(running_filter, db::TaskRepository::kMaxPageSize, ""); page.ok()) {
        for (const auto& t : page->tasks) {
            api::to_proto(t, running->add_tasks());
            // A robot may hold a chain: any of its running tasks will do as its goal.
            for (auto& r : *s.mutable_robots()) {
                if (t.robot_id && r.id() == *t.robot_id && r.current_task_id() == 0) {
                    r.set_current_task_id(t.id);
                }
            }
        }
    }

    // The last kRecentTasks by creation: walk from the watermark (everything the first time).
    std::deque<domain::Task> recent;
    db::TaskFilter recent_filter;
    recent_filter.created_after = watermark;
    std::string token;
    do {
        auto page = tasks_.list(recent_filter, db::TaskRepository::kMaxPageSize, token);
        if (!page.ok()) break;
        for (auto& t : page->tasks) {
            recent.push_back(std::move(t));
            if (recent.size() > kRecentTasks) recent.pop_front();
        }
        token = page->next_page_token;
    } while (!token.empty());
    if (!recent.empty()) watermark = recent.front().created_at;
    auto* recent_proto = s.mutable_recent_tasks();
    for (auto it = recent.rbegin(); it != recent.rend(); ++it) {
        api::to_proto(*it, plans_, recent_proto->add_tasks());  // newest first
    }

    auto& by_status = *s.mutable_task_counts();
    for (const auto& c : tasks_.count_by_status_and_type()) {
        const auto status = api::to_proto(c.status);
        by_status[v1::TaskStatus_Name(status)] += static_cast<std::uint32_t>(c.count);
        auto* count = s.add_task_counts_by_type();
        count->set_status(status);
        count->set_type(api::to_proto(c.type));
        count->set_count(static_cast<std::uint32_t>(c.count));
    }
    s.set_streams(static_cast<std::uint32_t>(open_streams_()));
    return s;
}

}  // namespace roomwise::app
