#pragma once

#include <functional>

#include "roomwise/v1/tasks.grpc.pb.h"
#include "services/plan_board.hpp"
#include "services/ports/task_store.hpp"
#include "services/task_submission.hpp"

namespace roomwise::api {

/// Tells a connected robot to stop tasks (used when a user cancels a running task).
using CancelNotifier = std::function<void(const domain::RobotId&, std::vector<domain::TaskId>,
                                          const std::string& reason)>;

/// roomwise.v1.TaskService over the task store: proto <-> domain and status mapping only.
class TaskServiceImpl final : public v1::TaskService::Service {
public:
    /// `on_new_work(n)` is told when n tasks were submitted (to wake idle robots). `plans`, when
    /// given, adds each pending task's latest dispatch plan to GetTask and ListTasks.
    TaskServiceImpl(services::TaskSubmission& submission, services::TaskStore& tasks,
                    const domain::Clock& clock, CancelNotifier notify,
                    std::function<void(std::size_t)> on_new_work = {},
                    const services::PlanBoard* plans = nullptr);

    grpc::Status SubmitTask(grpc::ServerContext*, const v1::SubmitTaskRequest*, v1::Task*) override;
    grpc::Status SubmitChain(grpc::ServerContext*, const v1::SubmitChainRequest*,
                             v1::SubmitChainResponse*) override;
    grpc::Status GetTask(grpc::ServerContext*, const v1::GetTaskRequest*, v1::Task*) override;
    grpc::Status ListTasks(grpc::ServerContext*, const v1::ListTasksRequest*,
                           v1::ListTasksResponse*) override;
    grpc::Status CancelTask(grpc::ServerContext*, const v1::CancelTaskRequest*, v1::Task*) override;

private:
    services::TaskSubmission& submission_;
    services::TaskStore& tasks_;
    const domain::Clock& clock_;
    CancelNotifier notify_;
    std::function<void(std::size_t)> on_new_work_;
    const services::PlanBoard* plans_;
};

/// Runs `body`, turning infrastructure exceptions into statuses with
/// services::status_from_current_exception: a store that cannot be reached -> UNAVAILABLE, a
/// store failure -> its status, anything else -> INTERNAL (logged). Nothing escapes a handler.
grpc::Status guarded(const char* method, const std::function<grpc::Status()>& body);

}  // namespace roomwise::api
