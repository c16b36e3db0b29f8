#include "prediction/building_predictor_config.hpp"

namespace roomwise::prediction {

PredictorConfig building_predictor_config(const domain::Building& building,
                                          std::chrono::minutes slot_length,
                                          double prior_strength) {
    PredictorConfig pc;
    pc.slot.slot_length = slot_length;
    pc.slot.pseudo_count = prior_strength;
    double sum = 0.0;
    for (const auto& d : building.doors) {
        sum += d.init_open_possibility;
        for (const auto& r : building.rooms) {
            if (r.id == d.room_id && !r.kind.empty()) pc.pooled.door_group[d.id] = r.kind;
        }
    }
    if (!building.doors.empty()) pc.prior_open = sum / static_cast<double>(building.doors.size());
    return pc;
}

}  // namespace roomwise::prediction
