#include "predict_eval/truth_profile.hpp"

#include <cctype>
#include <random>
#include <sstream>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/strings/string_view.h"
#include "absl/strings/strip.h"

namespace roomwise::tools {

absl::StatusOr<TruthProfile> TruthProfile::parse(const std::string& text,
                                                 const std::string& source) {
    std::map<domain::DoorId, Door> doors;
    std::istringstream in(text);
    std::string line;
    int line_no = 0;
    while (std::getline(in, line)) {
        ++line_no;
        const absl::string_view l = absl::StripAsciiWhitespace(line);
        if (l.empty() || std::isalpha(static_cast<unsigned char>(l.front())) != 0) continue;
        std::vector<absl::string_view> f = absl::StrSplit(l, ',');
        int id = 0, weekday = 0, hour = 0;
        double p = 0;
        if (f.size() != 6 || !absl::SimpleAtoi(f[0], &id) || !absl::SimpleAtoi(f[3], &weekday) ||
            !absl::SimpleAtoi(f[4], &hour) || !absl::SimpleAtod(f[5], &p) || weekday < 1 ||
            weekday > 7 || hour < 0 || hour > 23 || !(p >= 0 && p <= 1)) {
            return absl::InvalidArgumentError(absl::StrCat(
                source, ":", line_no,
                ": want door_id,room_id,room_kind,weekday(1-7),hour(0-23),probability(0-1): '",
                line, "'"));
        }
        auto& d = doors[id];
        d.id = id;
        d.room_kind = std::string(f[2]);
        d.p[static_cast<std::size_t>(weekday - 1)][static_cast<std::size_t>(hour)] = p;
    }
    TruthProfile t;
    for (auto& [_, d] : doors) t.doors.push_back(std::move(d));
    if (t.doors.empty()) return absl::InvalidArgumentError(absl::StrCat(source, ": no doors"));
    return t;
}

std::vector<DoorTrace> TruthProfile::simulate(domain::Timestamp start, int days, double dwell_min_s,
                                              double dwell_max_s, std::uint64_t seed) const {
    using namespace std::chrono;
    std::vector<DoorTrace> out;
    for (const auto& d : doors) {
        DoorTrace trace;
        trace.door = d.id;
        trace.group = d.room_kind;
        std::mt19937_64 rng(seed * 1000003ULL + static_cast<std::uint64_t>(d.id));
        std::uniform_real_distribution<double> dwell(dwell_min_s, dwell_max_s);
        auto p_at = [&](domain::Timestamp t) {
            const auto wt = domain::week_time_of(t);
            const auto hour = static_cast<std::size_t>(wt.time_of_day.count() / 3600);
            return d.p[static_cast<std::size_t>(wt.iso_weekday - 1)][hour];
        };
        const auto end = start + hours(24 * days);
        auto change = start;
        bool open = false;
        for (auto minute = start; minute < end; minute += minutes(1)) {
            const auto stamp = minute + seconds(59);
            while (change <= stamp) {
                open = std::bernoulli_distribution(p_at(change))(rng);
                change += duration_cast<domain::Duration>(duration<double>(dwell(rng)));
            }
            trace.rows.push_back({stamp, open});
        }
        out.push_back(std::move(trace));
    }
    return out;
}

}  // namespace roomwise::tools
