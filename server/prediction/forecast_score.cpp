#include "prediction/forecast_score.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace roomwise::prediction {

void ForecastScore::add(double p, bool open) {
    p = std::clamp(p, 0.0, 1.0);
    const double y = open ? 1.0 : 0.0;
    ++n_;
    brier_sum_ += (p - y) * (p - y);
    const double pc = std::clamp(p, kLogLossEpsilon, 1.0 - kLogLossEpsilon);
    log_loss_sum_ += open ? -std::log(pc) : -std::log(1.0 - pc);
    if ((p >= 0.5) != open) ++wrong_;
    auto& b = bins_[static_cast<std::size_t>(std::min(kBins - 1, static_cast<int>(p * kBins)))];
    ++b.count;
    b.sum_p += p;
    if (open) ++b.opened;
}

double ForecastScore::brier() const {
    return n_ == 0 ? std::numeric_limits<double>::quiet_NaN()
                   : brier_sum_ / static_cast<double>(n_);
}

double ForecastScore::log_loss() const {
    return n_ == 0 ? std::numeric_limits<double>::quiet_NaN()
                   : log_loss_sum_ / static_cast<double>(n_);
}

double ForecastScore::binary_error() const {
    return n_ == 0 ? std::numeric_limits<double>::quiet_NaN()
                   : static_cast<double>(wrong_) / static_cast<double>(n_);
}

}  // namespace roomwise::prediction
