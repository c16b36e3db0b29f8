#pragma once

#include <array>
#include <string>

namespace roomwise::prediction {

/// Scores of probability forecasts of a binary outcome (door open): accumulate with add(),
/// read the means. Log loss clips p to [kLogLossEpsilon, 1 - kLogLossEpsilon] so one confident
/// miss costs at most ln(1000) = 6.9 instead of infinity.
class ForecastScore {
public:
    static constexpr double kLogLossEpsilon = 1e-3;
    static constexpr int kBins = 10;  ///< calibration bins of width 0.1

    /// One forecast `p` (0..1) of an outcome `open`.
    void add(double p, bool open);

    [[nodiscard]] long count() const { return n_; }
    /// Mean (p - y)^2.
    [[nodiscard]] double brier() const;
    /// Mean -ln(p) if open, -ln(1 - p) if closed (natural log, clipped p).
    [[nodiscard]] double log_loss() const;
    /// Share of forecasts on the wrong side of 0.5 (p >= 0.5 means "open").
    [[nodiscard]] double binary_error() const;

    struct Bin {
        long count = 0;
        double sum_p = 0.0;
        long opened = 0;
    };
    /// Bin i holds forecasts in [i/10, (i+1)/10) (the last includes 1).
    [[nodiscard]] const std::array<Bin, kBins>& calibration() const { return bins_; }

private:
    long n_ = 0;
    double brier_sum_ = 0.0;
    double log_loss_sum_ = 0.0;
    long wrong_ = 0;
    std::array<Bin, kBins> bins_{};
};

}  // namespace roomwise::prediction
