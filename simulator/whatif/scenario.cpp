#include "whatif/scenario.hpp"

#include <algorithm>
#include <set>

#include "absl/strings/str_cat.h"

namespace roomwise::whatif {

absl::Status remove_stations(domain::Building& building, const std::vector<int>& ids) {
    std::set<int> remove;
    for (int id : ids) {
        const bool known = std::any_of(building.stations.begin(), building.stations.end(),
                                       [id](const auto& s) { return s.id == id; });
        if (!known) {
            std::string have;
            for (const auto& s : building.stations) absl::StrAppend(&have, have.empty() ? "" : ", ", s.id);
            return absl::InvalidArgumentError(absl::StrCat(
                "--remove-stations: the building has no station ", id, " (it has ", have, ")"));
        }
        if (!remove.insert(id).second) {
            return absl::InvalidArgumentError(
                absl::StrCat("--remove-stations: station ", id, " given twice"));
        }
    }
    if (!remove.empty() && remove.size() == building.stations.size()) {
        return absl::InvalidArgumentError(
            "--remove-stations: at least one charging station must remain");
    }
    std::erase_if(building.stations, [&](const auto& s) { return remove.count(s.id) > 0; });
    return absl::OkStatus();
}

}  // namespace roomwise::whatif
