#include "whatif/oracle_rows.hpp"

#include "domain/truth_slot.hpp"

namespace roomwise::whatif {

std::vector<domain::OpenPossibility> oracle_rows(const std::vector<sim::TruthRow>& truth) {
    std::vector<domain::OpenPossibility> out;
    out.reserve(truth.size());
    for (const auto& r : truth) {
        out.push_back(domain::truth_slot(r.door_id, r.iso_weekday, r.hour, r.open_probability));
    }
    return out;
}

}  // namespace roomwise::whatif
