#pragma once

#include <chrono>
#include <optional>
#include <span>
#include <vector>

#include "absl/status/statusor.h"
#include "allocator/allocator.hpp"
#include "allocator/decision.hpp"
#include "domain/task.hpp"
#include "domain/time.hpp"
#include "services/ports/task_store.hpp"

namespace roomwise::services {

/// The services' side of a task kind (the allocator's side: allocator/task_kind.hpp): how an
/// offer of this kind is claimed in the store and what a lost race leaves out of the next
/// decision. One implementation per kind, each `final` in its own file; offer_claims() lists
/// them.
class OfferClaim {
public:
    virtual ~OfferClaim() = default;

    /// The offers this claims (Offer::type).
    [[nodiscard]] virtual domain::TaskType type() const = 0;

    /// Claims `offer` for `robot` with `lease`: the claimed (or created) tasks in execution
    /// order; ABORTED (is_lost_race) when another request won it.
    [[nodiscard]] virtual absl::StatusOr<std::vector<domain::Task>> claim(
        TaskStore& tasks, const domain::RobotId& robot, const allocator::Offer& offer,
        domain::Timestamp now, std::chrono::seconds lease) const = 0;

    /// After a lost race: leaves what `offer` wanted out of the next decision.
    virtual void exclude(const allocator::Offer& offer, allocator::AllocateOptions& out) const = 0;
};

/// Claims execute chains (TaskStore::claim_execute).
class ExecuteClaim final : public OfferClaim {
public:
    [[nodiscard]] domain::TaskType type() const override { return domain::TaskType::kExecute; }
    [[nodiscard]] absl::StatusOr<std::vector<domain::Task>> claim(
        TaskStore& tasks, const domain::RobotId& robot, const allocator::Offer& offer,
        domain::Timestamp now, std::chrono::seconds lease) const override;
    void exclude(const allocator::Offer& offer, allocator::AllocateOptions& out) const override;
};

/// Creates and claims a gather task for the offer's door.
class GatherClaim final : public OfferClaim {
public:
    [[nodiscard]] domain::TaskType type() const override {
        return domain::TaskType::kGatherEnvironmentInfo;
    }
    [[nodiscard]] absl::StatusOr<std::vector<domain::Task>> claim(
        TaskStore& tasks, const domain::RobotId& robot, const allocator::Offer& offer,
        domain::Timestamp now, std::chrono::seconds lease) const override;
    void exclude(const allocator::Offer& offer, allocator::AllocateOptions& out) const override;
};

/// Creates a charging task and reserves the offer's station.
class ChargingClaim final : public OfferClaim {
public:
    [[nodiscard]] domain::TaskType type() const override { return domain::TaskType::kCharging; }
    [[nodiscard]] absl::StatusOr<std::vector<domain::Task>> claim(
        TaskStore& tasks, const domain::RobotId& robot, const allocator::Offer& offer,
        domain::Timestamp now, std::chrono::seconds lease) const override;
    void exclude(const allocator::Offer& offer, allocator::AllocateOptions& out) const override;
};

/// The claim of offers of `type`; every domain::TaskType has one.
[[nodiscard]] const OfferClaim& offer_claim(domain::TaskType type);

}  // namespace roomwise::services
