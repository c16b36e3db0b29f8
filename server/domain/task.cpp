#include "domain/task.hpp"

#include <array>
#include <utility>

namespace roomwise::domain {
namespace {
constexpr std::array<std::pair<TaskType, std::string_view>, 3> kTypeNames{{
    {TaskType::kGatherEnvironmentInfo, "GatherEnvironmentInfo"},
    {TaskType::kExecute, "Execute"},
    {TaskType::kCharging, "Charging"},
}};
constexpr std::array<std::pair<TaskStatus, std::string_view>, 5> kStatusNames{{
    {TaskStatus::kPending, "Pending"},
    {TaskStatus::kRunning, "Running"},
    {TaskStatus::kRanToCompletion, "RanToCompletion"},
    {TaskStatus::kCanceled, "Canceled"},
    {TaskStatus::kError, "Error"},
}};
}  // namespace

std::string_view to_string(TaskType t) {
    for (const auto& [v, n] : kTypeNames) {
        if (v == t) return n;
    }
    return "Unknown";
}
std::string_view to_string(TaskStatus s) {
    for (const auto& [v, n] : kStatusNames) {
        if (v == s) return n;
    }
    return "Unknown";
}
std::optional<TaskType> task_type_from_string(std::string_view s) {
    for (const auto& [v, n] : kTypeNames) {
        if (n == s) return v;
    }
    return std::nullopt;
}
std::optional<TaskStatus> task_status_from_string(std::string_view s) {
    for (const auto& [v, n] : kStatusNames) {
        if (n == s) return v;
    }
    return std::nullopt;
}

bool missed_deadline(const Task& t, Timestamp now) {
    if (!t.deadline || *t.deadline >= now) return false;
    if (!is_final(t.status)) return true;
    return t.finish_time && *t.finish_time > *t.deadline;
}

}  // namespace roomwise::domain

