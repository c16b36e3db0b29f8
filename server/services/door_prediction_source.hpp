#pragma once

#include <string>

#include "domain/building.hpp"
#include "domain/open_possibility.hpp"
#include "domain/time.hpp"

namespace roomwise::services {

/// The active model as users see it: the lookup the allocator reads (the predictor, the
/// thesis's table, or the truth in oracle mode), how uncertain it is and what it is called.
/// Implementations must be safe to read from many threads (the lookups they wrap are).
class DoorPredictionSource {
public:
    virtual ~DoorPredictionSource() = default;

    /// "table", "oracle", or the predictor's name ("auto", "pooled", ...).
    [[nodiscard]] virtual std::string model() const = 0;
    /// The lookup the allocator reads; its possibility(door, at) is the prediction.
    [[nodiscard]] virtual const domain::OpenPossibilityLookup& lookup() const = 0;
    /// Approximate standard deviation (0..0.5) of lookup().possibility(door, at).
    [[nodiscard]] virtual double uncertainty(domain::DoorId door, domain::Timestamp at) const = 0;
    /// What the model uses for `door` in a few words; empty when there is nothing to say.
    [[nodiscard]] virtual std::string describe(domain::DoorId /*door*/) const { return {}; }
};

}  // namespace roomwise::services
