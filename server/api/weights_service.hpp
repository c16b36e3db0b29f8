#pragma once

#include <functional>

#include "domain/clock.hpp"
#include "roomwise/v1/weights.grpc.pb.h"
#include "services/ports/weights_store.hpp"

namespace roomwise::api {

/// roomwise.v1.WeightsService over the weights store. `on_change` lets the server refresh its
/// cached cost model at once.
class WeightsServiceImpl final : public v1::WeightsService::Service {
public:
    WeightsServiceImpl(services::WeightsStore& weights, const domain::Clock& clock,
                       std::function<void(const domain::CostModel&)> on_change);

    grpc::Status GetWeights(grpc::ServerContext*, const v1::GetWeightsRequest*, v1::Weights*) override;
    grpc::Status UpdateWeights(grpc::ServerContext*, const v1::UpdateWeightsRequest*,
                               v1::Weights*) override;

private:
    services::WeightsStore& weights_;
    const domain::Clock& clock_;
    std::function<void(const domain::CostModel&)> on_change_;
};

/// Checks a cost model: every weight finite and non-negative, thresholds within 0..100.
/// The error names the field and its value.
[[nodiscard]] absl::Status validate(const domain::CostModel& m);

}  // namespace roomwise::api
