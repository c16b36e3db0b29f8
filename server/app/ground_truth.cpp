#include "app/ground_truth.hpp"

#include <cstdio>
#include <fstream>

#include "absl/strings/str_cat.h"

namespace roomwise::app {

absl::StatusOr<std::vector<domain::OpenPossibility>> read_ground_truth(const std::string& path) {
    std::ifstream in(path);
    if (!in) return absl::NotFoundError(absl::StrCat("ground truth '", path, "' cannot be read"));
    std::vector<domain::OpenPossibility> rows;
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (line.empty() || line.rfind("door_id", 0) == 0) continue;  // header
        int door = 0, room = 0, weekday = 0, hour = 0;
        char kind[64];
        double p = 0;
        if (std::sscanf(line.c_str(), "%d,%d,%63[^,],%d,%d,%lf", &door, &room, kind, &weekday,
                        &hour, &p) != 6 ||
            weekday < 1 || weekday > 7 || hour < 0 || hour > 23 || p < 0 || p > 1) {
            return absl::InvalidArgumentError(
                absl::StrCat("ground truth '", path, "' line ", number, ": malformed: ", line));
        }
        domain::OpenPossibility row;
        row.door_id = door;
        row.iso_weekday = weekday;
        row.slot_start = std::chrono::hours(hour);
        row.slot_end = std::chrono::hours(hour + 1);
        row.init_possibility = p;
        row.possibility = p;
        rows.push_back(row);
    }
    return rows;
}

}  // namespace roomwise::app
