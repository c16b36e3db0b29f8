#include "services/offer_claim.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace roomwise::services {
namespace {

/// A created-and-claimed single task as the chain the Dispatcher expects.
absl::StatusOr<std::vector<domain::Task>> as_chain(absl::StatusOr<domain::Task> t) {
    if (!t.ok()) return t.status();
    return std::vector<domain::Task>{*std::move(t)};
}

}  // namespace

absl::StatusOr<std::vector<domain::Task>> ExecuteClaim::claim(
    TaskStore& tasks, const domain::RobotId& robot, const allocator::Offer& offer,
    domain::Timestamp now, std::chrono::seconds lease) const {
    return tasks.claim_execute(robot, offer.task_ids, now, lease);
}

void ExecuteClaim::exclude(const allocator::Offer& offer, allocator::AllocateOptions& out) const {
    for (auto id : offer.task_ids) out.excluded_tasks.insert(id);
}

absl::StatusOr<std::vector<domain::Task>> GatherClaim::claim(
    TaskStore& tasks, const domain::RobotId& robot, const allocator::Offer& offer,
    domain::Timestamp now, std::chrono::seconds lease) const {
    const auto door = static_cast<domain::DoorId>(offer.goals.front().target_id);
    return as_chain(tasks.create_and_claim_gather(robot, door, now, lease));
}

void GatherClaim::exclude(const allocator::Offer& offer, allocator::AllocateOptions& out) const {
    out.excluded_doors.insert(static_cast<domain::DoorId>(offer.goals.front().target_id));
}

absl::StatusOr<std::vector<domain::Task>> ChargingClaim::claim(
    TaskStore& tasks, const domain::RobotId& robot, const allocator::Offer& offer,
    domain::Timestamp now, std::chrono::seconds lease) const {
    const auto station = static_cast<domain::StationId>(offer.goals.front().target_id);
    return as_chain(tasks.create_and_claim_charging(robot, station, now, lease));
}

void ChargingClaim::exclude(const allocator::Offer& offer, allocator::AllocateOptions& out) const {
    out.excluded_stations.insert(static_cast<domain::StationId>(offer.goals.front().target_id));
}

const OfferClaim& offer_claim(domain::TaskType type) {
    static const ExecuteClaim execute;
    static const GatherClaim gather;
    static const ChargingClaim charging;
    static const std::array<const OfferClaim*, 3> all{&execute, &gather, &charging};
    for (const OfferClaim* c : all) {
        if (c->type() == type) return *c;
    }
    throw std::logic_error("no claim for task type " + std::string(domain::to_string(type)));
}

}  // namespace roomwise::services
