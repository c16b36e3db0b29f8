#include "robot_agent/task_proto.hpp"

#include "common/proto_convert.hpp"

namespace roomwise::agent {

namespace v1 = roomwise::v1;

TaskKind kind_from_proto(v1::TaskType t) {
    switch (t) {
        case v1::TASK_TYPE_GATHER_ENVIRONMENT_INFO: return TaskKind::kGather;
        case v1::TASK_TYPE_CHARGING: return TaskKind::kCharging;
        default: return TaskKind::kExecute;
    }
}

v1::TaskType kind_to_proto(TaskKind k) {
    switch (k) {
        case TaskKind::kGather: return v1::TASK_TYPE_GATHER_ENVIRONMENT_INFO;
        case TaskKind::kCharging: return v1::TASK_TYPE_CHARGING;
        case TaskKind::kExecute: return v1::TASK_TYPE_EXECUTE;
    }
    return v1::TASK_TYPE_UNSPECIFIED;
}

TaskAssignment from_proto(const v1::TaskGoal& g) {
    TaskAssignment t;
    t.task_ids.assign(g.task_ids().begin(), g.task_ids().end());
    t.kind = kind_from_proto(g.type());
    for (const auto& goal : g.goals()) {
        TaskGoalPoint p;
        p.task_id = goal.task_id();
        p.point = common::from_proto(goal.point());
        if (goal.has_expected_arrival()) p.expected_arrival = common::from_proto(goal.expected_arrival());
        p.door_id = goal.door_id();
        t.goals.push_back(p);
    }
    for (const auto& w : g.path()) t.path.push_back({w.x(), w.y()});
    t.attempt_token = g.attempt_token();
    t.station_id = g.station_id();
    t.door_id = g.door_id();
    t.charge_to_pct = g.charge_to() > 0.0 ? g.charge_to() : 100.0;
    if (t.task_ids.empty()) {
        for (const auto& goal : t.goals) t.task_ids.push_back(goal.task_id);
    }
    return t;
}

std::string ids_text(const std::vector<int64_t>& ids) {
    std::string out;
    for (auto id : ids) out += (out.empty() ? "" : ",") + std::to_string(id);
    return "[" + out + "]";
}

}  // namespace roomwise::agent
