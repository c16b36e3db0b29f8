#include "api/weights_service.hpp"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "api/convert.hpp"
#include "api/task_service.hpp"

namespace roomwise::api {

absl::Status validate(const domain::CostModel& m) {
    const std::pair<const char*, double> weights[] = {
        {"execute.battery", m.execute.battery},     {"execute.waiting", m.execute.waiting},
        {"execute.possibility", m.execute.possibility}, {"execute.priority", m.execute.priority},
        {"execute.threshold", m.execute.threshold}, {"door.battery", m.door.battery},
        {"door.time", m.door.time},                 {"door.possibility", m.door.possibility},
        {"door.is_used", m.door.is_used},           {"station.battery", m.station.battery},
        {"station.time", m.station.time}};
    for (const auto& [name, v] : weights) {
        if (!std::isfinite(v) || v < 0) {
            return absl::InvalidArgumentError(
                absl::StrCat("weights.", name, " must be a finite number >= 0, got ", v));
        }
    }
    const std::pair<const char*, double> pcts[] = {
        {"thresholds.charging_battery", m.thresholds.charging_battery_pct},
        {"thresholds.reserve_battery", m.thresholds.reserve_battery_pct},
        {"thresholds.charge_target", m.thresholds.charge_target_pct}};
    for (const auto& [name, v] : pcts) {
        if (!std::isfinite(v) || v < 0 || v > 100) {
            return absl::InvalidArgumentError(
                absl::StrCat("weights.", name, " must be a percentage 0..100, got ", v));
        }
    }
    if (m.thresholds.charge_target_pct <= m.thresholds.charging_battery_pct) {
        return absl::InvalidArgumentError(absl::StrCat(
            "weights.thresholds.charge_target (", m.thresholds.charge_target_pct,
            ") must be above thresholds.charging_battery (", m.thresholds.charging_battery_pct, ")"));
    }
    return absl::OkStatus();
}

WeightsServiceImpl::WeightsServiceImpl(services::WeightsStore& weights, const domain::Clock& clock,
                                       std::function<void(const domain::CostModel&)> on_change)
    : weights_(weights), clock_(clock), on_change_(std::move(on_change)) {}

grpc::Status WeightsServiceImpl::GetWeights(grpc::ServerContext*, const v1::GetWeightsRequest*,
                                            v1::Weights* out) {
    return guarded("GetWeights", [&] {
        to_proto(weights_.get(), out);
        return grpc::Status::OK;
    });
}

grpc::Status WeightsServiceImpl::UpdateWeights(grpc::ServerContext*,
                                               const v1::UpdateWeightsRequest* req, v1::Weights* out) {
    return guarded("UpdateWeights", [&] {
        if (!req->has_weights()) {
            return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "weights is required");
        }
        const auto model = from_proto(req->weights());
        if (auto st = validate(model); !st.ok()) return to_grpc(st);
        if (auto st = weights_.update(model, clock_.now()); !st.ok()) return to_grpc(st);
        if (on_change_) on_change_(model);
        to_proto(model, out);
        return grpc::Status::OK;
    });
}

}  // namespace roomwise::api
