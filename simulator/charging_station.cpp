#include "simulator/charging_station.hpp"

#include <algorithm>

#include "absl/strings/str_cat.h"

namespace roomwise::sim {

const char* to_string(StationState s) {
    switch (s) {
        case StationState::kFree: return "free";
        case StationState::kCharging: return "charging";
        case StationState::kChargingFinished: return "charging finished";
    }
    return "?";
}

absl::Status ChargingStation::start(const std::string& robot_id, double battery_pct, double charge_to_pct) {
    if (snapshot_.state != StationState::kFree) {
        return absl::FailedPreconditionError(absl::StrCat("station ", snapshot_.id, " is ",
                                                          to_string(snapshot_.state), " with robot ",
                                                          snapshot_.robot_id));
    }
    if (!(battery_pct >= 0.0 && battery_pct <= 100.0) || !(charge_to_pct > 0.0 && charge_to_pct <= 100.0)) {
        return absl::InvalidArgumentError(absl::StrCat("station ", snapshot_.id, ": battery ", battery_pct,
                                                       " % and charge_to ", charge_to_pct,
                                                       " % must lie in 0..100"));
    }
    snapshot_.robot_id = robot_id;
    snapshot_.battery_pct = battery_pct;
    charge_to_pct_ = charge_to_pct;
    if (battery_pct >= charge_to_pct) {
        snapshot_.state = StationState::kChargingFinished;
        snapshot_.remaining_s = 0.0;
    } else {
        snapshot_.state = StationState::kCharging;
        snapshot_.remaining_s = (charge_to_pct - battery_pct) / config_.rate_pct_per_s;
    }
    return absl::OkStatus();
}

bool ChargingStation::step(domain::Seconds dt) {
    if (snapshot_.state != StationState::kCharging || dt.count() <= 0.0) return false;
    snapshot_.battery_pct = std::min(charge_to_pct_, snapshot_.battery_pct + config_.rate_pct_per_s * dt.count());
    snapshot_.remaining_s = (charge_to_pct_ - snapshot_.battery_pct) / config_.rate_pct_per_s;
    if (snapshot_.battery_pct >= charge_to_pct_ - 1e-9) {
        snapshot_.battery_pct = charge_to_pct_;
        snapshot_.remaining_s = 0.0;
        snapshot_.state = StationState::kChargingFinished;
        return true;
    }
    return false;
}

absl::Status ChargingStation::leave(const std::string& robot_id) {
    if (snapshot_.state == StationState::kFree) {
        return absl::FailedPreconditionError(absl::StrCat("station ", snapshot_.id, " is already free"));
    }
    if (robot_id != snapshot_.robot_id) {
        return absl::FailedPreconditionError(absl::StrCat("station ", snapshot_.id, " holds robot ",
                                                          snapshot_.robot_id, ", not ", robot_id));
    }
    snapshot_.state = StationState::kFree;
    snapshot_.robot_id.clear();
    snapshot_.battery_pct = 0.0;
    snapshot_.remaining_s = 0.0;
    return absl::OkStatus();
}

}  // namespace roomwise::sim
