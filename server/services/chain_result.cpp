#include "services/chain_result.hpp"

#include <algorithm>

namespace roomwise::services {

ChainTaskOutcome chain_task_outcome(bool succeeded, std::string_view description,
                                    int goals_reached, int index) {
    ChainTaskOutcome out{TaskOutcome::kSucceeded, std::string(description)};
    if (succeeded) return out;
    goals_reached = std::max(goals_reached, 0);  // a robot's negative count means none
    if (index < goals_reached) return out;  // reached before the chain failed
    out.outcome = TaskOutcome::kFailed;
    if (description == "canceled") {
        // The canceled tasks have a new token (the result is stale for them); one still
        // Running was not canceled: it goes back to the queue, not to Canceled.
        out.reason = "not attempted: the robot's assignment was stopped by a cancel";
    } else if (index > goals_reached) {
        out.reason = "not attempted: an earlier goal failed (" + std::string(description) + ")";
    }
    return out;
}

}  // namespace roomwise::services
