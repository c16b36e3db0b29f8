#include "prediction/building_predictor_config.hpp"

namespace roomwise::prediction {

PredictorConfig building_predictor_config(const domain::Building& building,
                                          const domain::PossibilityLearning& learning) {
    PredictorConfig pc;
    pc.slot.slot_length = learning.slot_length;
    pc.slot.pseudo_count = learning.pseudo_count;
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
