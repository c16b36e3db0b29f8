#pragma once

#include <memory>
#include <shared_mutex>
#include <span>
#include <string>

#include "domain/measurement.hpp"
#include "domain/open_possibility.hpp"
#include "prediction/predictor.hpp"

namespace roomwise::prediction {

/// A Predictor shared by a server's threads, read by the allocator as its
/// domain::OpenPossibilityLookup: many readers at once, one writer at a time.
class SharedPredictor final : public domain::OpenPossibilityLookup {
public:
    /// Precondition: model != nullptr.
    explicit SharedPredictor(std::unique_ptr<Predictor> model);

    /// Predictor::p_open.
    [[nodiscard]] double possibility(domain::DoorId door, domain::Timestamp at) const override;
    /// Predictor::p_open_over on [at - half_width, at + half_width] (the arrival window).
    [[nodiscard]] double possibility_around(domain::DoorId door, domain::Timestamp at,
                                            domain::Duration half_width) const override;
    [[nodiscard]] double uncertainty(domain::DoorId door, domain::Timestamp at) const;
    [[nodiscard]] std::string describe(domain::DoorId door) const;
    [[nodiscard]] std::string name() const;

    /// Predictor::observe for each measurement, in the order given.
    void observe(std::span<const domain::Measurement> measurements);
    /// Predictor::rebuild.
    void rebuild(std::span<const domain::Measurement> measurements);

private:
    mutable std::shared_mutex mu_;
    std::unique_ptr<Predictor> model_;
};

}  // namespace roomwise::prediction
