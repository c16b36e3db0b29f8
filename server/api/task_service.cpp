#include "api/task_service.hpp"

#include <spdlog/spdlog.h>

#include "absl/strings/str_cat.h"
#include "api/convert.hpp"
#include "api/request_validation.hpp"
#include "services/ports/store_errors.hpp"

namespace roomwise::api {

grpc::Status guarded(const char* method, const std::function<grpc::Status()>& body) {
    try {
        return body();
    } catch (...) {
        const auto st = services::status_from_current_exception();
        if (absl::IsUnavailable(st)) {
            spdlog::warn("{}: {}", method, std::string(st.message()));
        } else {
            spdlog::error("{}: {}", method, std::string(st.message()));
        }
        return to_grpc(st);
    }
}

TaskServiceImpl::TaskServiceImpl(services::TaskSubmission& submission, services::TaskStore& tasks,
                                 const domain::Clock& clock, CancelNotifier notify,
                                 std::function<void(std::size_t)> on_new_work,
                                 const services::PlanBoard* plans)
    : submission_(submission), tasks_(tasks), clock_(clock), notify_(std::move(notify)),
      on_new_work_(std::move(on_new_work)), plans_(plans) {}

grpc::Status TaskServiceImpl::SubmitTask(grpc::ServerContext*, const v1::SubmitTaskRequest* req,
                                         v1::Task* out) {
    return guarded("SubmitTask", [&] {
        if (auto st = validate(*req); !st.ok()) return to_grpc(st);
        services::ExecuteRequest r;
        r.target = {req->target().x(), req->target().y()};
        r.priority = req->priority();
        if (req->has_earliest_start()) r.earliest_start = from_proto(req->earliest_start());
        if (req->dependency() != 0) r.dependency = req->dependency();
        r.description = req->description();
        if (req->has_deadline()) r.deadline = from_proto(req->deadline());
        auto task = submission_.submit(r);
        if (!task.ok()) return to_grpc(task.status());
        to_proto(*task, out);
        if (on_new_work_) on_new_work_(1);
        return grpc::Status::OK;
    });
}

grpc::Status TaskServiceImpl::SubmitChain(grpc::ServerContext*, const v1::SubmitChainRequest* req,
                                          v1::SubmitChainResponse* out) {
    return guarded("SubmitChain", [&] {
        if (auto st = validate(*req); !st.ok()) return to_grpc(st);
        std::vector<domain::Point2> points;
        for (const auto& p : req->points()) points.push_back({p.x(), p.y()});
        std::optional<domain::Timestamp> earliest;
        if (req->has_earliest_start()) earliest = from_proto(req->earliest_start());
        std::optional<domain::Timestamp> deadline;
        if (req->has_deadline()) deadline = from_proto(req->deadline());
        auto tasks = submission_.submit_chain(points, req->priority(), earliest, req->description(),
                                              deadline);
        if (!tasks.ok()) return to_grpc(tasks.status());
        for (const auto& t : *tasks) to_proto(t, out->add_tasks());
        if (on_new_work_) on_new_work_(1);  // a chain goes to one robot
        return grpc::Status::OK;
    });
}

grpc::Status TaskServiceImpl::GetTask(grpc::ServerContext*, const v1::GetTaskRequest* req,
                                      v1::Task* out) {
    return guarded("GetTask", [&] {
        auto task = tasks_.get(req->id());
        if (!task.ok()) return to_grpc(task.status());
        to_proto(*task, plans_, out);
        return grpc::Status::OK;
    });
}

grpc::Status TaskServiceImpl::ListTasks(grpc::ServerContext*, const v1::ListTasksRequest* req,
                                        v1::ListTasksResponse* out) {
    return guarded("ListTasks", [&] {
        auto f = task_filter_from_proto(*req);
        if (!f.ok()) return to_grpc(f.status());
        auto page = tasks_.list(*f, req->page_size(), req->page_token());
        if (!page.ok()) return to_grpc(page.status());
        for (const auto& t : page->tasks) to_proto(t, plans_, out->add_tasks());
        out->set_next_page_token(page->next_page_token);
        return grpc::Status::OK;
    });
}

grpc::Status TaskServiceImpl::CancelTask(grpc::ServerContext*, const v1::CancelTaskRequest* req,
                                         v1::Task* out) {
    return guarded("CancelTask", [&] {
        if (auto st = validate(*req); !st.ok()) return to_grpc(st);
        auto r = tasks_.cancel(req->id(), clock_.now());
        if (!r.ok()) return to_grpc(r.status());
        if (r->notify_robot && notify_) {
            notify_(*r->notify_robot, r->notify_task_ids,
                    req->reason().empty() ? "canceled by a user" : req->reason());
        }
        to_proto(r->task, out);
        return grpc::Status::OK;
    });
}

}  // namespace roomwise::api
