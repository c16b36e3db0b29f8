#include "prediction/shared_predictor.hpp"

#include <mutex>
#include <stdexcept>

namespace roomwise::prediction {

SharedPredictor::SharedPredictor(std::unique_ptr<Predictor> model) : model_(std::move(model)) {
    if (model_ == nullptr) throw std::invalid_argument("SharedPredictor needs a model");
}

double SharedPredictor::possibility(domain::DoorId door, domain::Timestamp at) const {
    std::shared_lock lock(mu_);
    return model_->p_open(door, at);
}

double SharedPredictor::possibility_around(domain::DoorId door, domain::Timestamp at,
                                           domain::Duration half_width) const {
    std::shared_lock lock(mu_);
    return model_->p_open_over(door, at - half_width, at + half_width);
}

double SharedPredictor::uncertainty(domain::DoorId door, domain::Timestamp at) const {
    std::shared_lock lock(mu_);
    return model_->uncertainty(door, at);
}

std::string SharedPredictor::describe(domain::DoorId door) const {
    std::shared_lock lock(mu_);
    return model_->describe(door);
}

std::string SharedPredictor::name() const {
    std::shared_lock lock(mu_);
    return std::string(model_->name());
}

void SharedPredictor::observe(std::span<const domain::Measurement> measurements) {
    std::unique_lock lock(mu_);
    for (const auto& m : measurements) model_->observe(m.door_id, m.measured_at, m.open);
}

void SharedPredictor::rebuild(std::span<const domain::Measurement> measurements) {
    std::unique_lock lock(mu_);
    model_->rebuild(measurements);
}

}  // namespace roomwise::prediction
