#include "app/ground_truth.hpp"

#include <fstream>
#include <sstream>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "domain/truth_slot.hpp"

namespace roomwise::app {

absl::StatusOr<std::vector<GroundTruthRow>> read_ground_truth(const std::string& path) {
    std::ifstream in(path);
    if (!in) return absl::NotFoundError(absl::StrCat("ground truth '", path, "' cannot be read"));
    std::vector<GroundTruthRow> rows;
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (line.empty() || line.rfind("door_id", 0) == 0) continue;  // header
        std::vector<std::string> f;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
        GroundTruthRow r;
        const bool ok = f.size() == 6 && absl::SimpleAtoi(f[0], &r.door_id) &&
                        absl::SimpleAtoi(f[1], &r.room_id) &&
                        absl::SimpleAtoi(f[3], &r.iso_weekday) && absl::SimpleAtoi(f[4], &r.hour) &&
                        absl::SimpleAtod(f[5], &r.open_probability) && r.iso_weekday >= 1 &&
                        r.iso_weekday <= 7 && r.hour >= 0 && r.hour <= 23 &&
                        r.open_probability >= 0 && r.open_probability <= 1;
        if (!ok) {
            return absl::InvalidArgumentError(
                absl::StrCat("ground truth '", path, "' line ", number, ": malformed: ", line));
        }
        r.room_kind = f[2];
        rows.push_back(std::move(r));
    }
    return rows;
}

std::vector<domain::OpenPossibility> as_open_possibilities(const std::vector<GroundTruthRow>& rows) {
    std::vector<domain::OpenPossibility> out;
    out.reserve(rows.size());
    for (const auto& r : rows) {
        out.push_back(domain::truth_slot(r.door_id, r.iso_weekday, r.hour, r.open_probability));
    }
    return out;
}

}  // namespace roomwise::app
