#pragma once

#include "common/time.hpp"

namespace roomwise::vda5050 {

/// The server's (possibly simulated) clock as its Welcome describes it (ClockInfo): VDA 5050
/// vehicles stamp messages with wall UTC; the server stores measurements in its own time.
struct ServerTime {
    common::Timestamp epoch;
    common::Timestamp wall_anchor;
    double speed = 1.0;

    /// The server time at wall time `wall`: epoch + speed * (wall - anchor).
    [[nodiscard]] common::Timestamp at(common::Timestamp wall) const {
        return common::add(epoch, common::Seconds(wall - wall_anchor) * speed);
    }
};

}  // namespace roomwise::vda5050
