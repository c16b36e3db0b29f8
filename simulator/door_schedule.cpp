#include "simulator/door_schedule.hpp"

#include <yaml-cpp/yaml.h>

#include <vector>

#include "absl/strings/str_cat.h"

namespace roomwise::sim {
namespace {

absl::StatusOr<std::vector<int>> parse_days(const YAML::Node& n, const std::string& where) {
    if (!n) return std::vector<int>{1, 2, 3, 4, 5, 6, 7};
    if (n.IsScalar()) {
        const auto s = n.as<std::string>();
        if (s == "all") return std::vector<int>{1, 2, 3, 4, 5, 6, 7};
        if (s == "weekdays") return std::vector<int>{1, 2, 3, 4, 5};
        if (s == "weekend") return std::vector<int>{6, 7};
        return absl::InvalidArgumentError(
            absl::StrCat(where, ": days '", s, "' is not all, weekdays, weekend or a list of 1..7"));
    }
    std::vector<int> out;
    for (const auto& d : n) {
        const int v = d.as<int>();
        if (v < 1 || v > 7) {
            return absl::InvalidArgumentError(absl::StrCat(where, ": weekday ", v, " is not in 1..7"));
        }
        out.push_back(v);
    }
    return out;
}

absl::Status check_probability(double p, const std::string& where) {
    if (!(p >= 0.0 && p <= 1.0)) {
        return absl::InvalidArgumentError(absl::StrCat(where, ": probability ", p, " is not in [0, 1]"));
    }
    return absl::OkStatus();
}

// A profile node: {base: p, rules: [{days, hours: [from, to), p}, ...]}; later rules win.
absl::StatusOr<OpenProfile> parse_profile(const YAML::Node& n, const std::string& where) {
    OpenProfile out;
    const double base = n["base"] ? n["base"].as<double>() : 0.0;
    if (auto s = check_probability(base, where + " base"); !s.ok()) return s;
    for (auto& day : out.p) day.fill(base);
    if (!n["rules"]) return out;
    int index = 0;
    for (const auto& r : n["rules"]) {
        const std::string rw = absl::StrCat(where, " rule ", index++);
        auto days = parse_days(r["days"], rw);
        if (!days.ok()) return days.status();
        if (!r["hours"] || !r["hours"].IsSequence() || r["hours"].size() != 2 || !r["p"]) {
            return absl::InvalidArgumentError(absl::StrCat(rw, ": needs hours: [from, to] and p"));
        }
        const int from = r["hours"][0].as<int>();
        const int to = r["hours"][1].as<int>();
        if (from < 0 || to > 24 || from >= to) {
            return absl::InvalidArgumentError(
                absl::StrCat(rw, ": hours [", from, ", ", to, "] must satisfy 0 <= from < to <= 24"));
        }
        const double p = r["p"].as<double>();
        if (auto s = check_probability(p, rw); !s.ok()) return s;
        for (int d : *days) {
            for (int h = from; h < to; ++h) {
                out.p[static_cast<std::size_t>(d - 1)][static_cast<std::size_t>(h)] = p;
            }
        }
    }
    return out;
}

}  // namespace

absl::StatusOr<DoorSchedule> DoorSchedule::parse(std::string_view yaml_text) {
    DoorSchedule out;
    try {
        const YAML::Node root = YAML::Load(std::string(yaml_text));
        if (!root.IsMap()) return absl::InvalidArgumentError("door schedule: expected a mapping at the top");
        if (const auto d = root["dwell_minutes"]) {
            if (!d.IsSequence() || d.size() != 2) {
                return absl::InvalidArgumentError("door schedule: dwell_minutes must be [min, max]");
            }
            const double lo = d[0].as<double>();
            const double hi = d[1].as<double>();
            if (!(lo > 0.0 && hi >= lo)) {
                return absl::InvalidArgumentError(
                    absl::StrCat("door schedule: dwell_minutes [", lo, ", ", hi, "] needs 0 < min <= max"));
            }
            out.dwell_min_ = domain::Seconds{lo * 60.0};
            out.dwell_max_ = domain::Seconds{hi * 60.0};
        }
        if (const auto profiles = root["profiles"]) {
            for (const auto& kv : profiles) {
                const auto kind = kv.first.as<std::string>();
                auto p = parse_profile(kv.second, "profile " + kind);
                if (!p.ok()) return p.status();
                out.profiles_[kind] = *p;
            }
        }
        const std::string default_name = root["default_profile"] ? root["default_profile"].as<std::string>() : "default";
        if (auto it = out.profiles_.find(default_name); it != out.profiles_.end()) {
            out.default_ = it->second;
        } else {
            return absl::InvalidArgumentError(
                absl::StrCat("door schedule: default profile '", default_name, "' is not defined"));
        }
        if (const auto doors = root["doors"]) {
            for (const auto& d : doors) {
                if (!d["door"]) return absl::InvalidArgumentError("door schedule: a doors entry lacks 'door'");
                const int id = d["door"].as<int>();
                const std::string where = absl::StrCat("door ", id);
                if (d["profile"]) {
                    const auto name = d["profile"].as<std::string>();
                    auto it = out.profiles_.find(name);
                    if (it == out.profiles_.end()) {
                        return absl::InvalidArgumentError(absl::StrCat(where, ": unknown profile '", name, "'"));
                    }
                    out.doors_[id] = it->second;
                } else {
                    auto p = parse_profile(d, where);
                    if (!p.ok()) return p.status();
                    out.doors_[id] = *p;
                }
            }
        }
    } catch (const YAML::Exception& e) {
        return absl::InvalidArgumentError(absl::StrCat("door schedule: ", e.what()));
    }
    return out;
}

const OpenProfile& DoorSchedule::profile_for(int door_id, const std::string& room_kind) const {
    if (auto it = doors_.find(door_id); it != doors_.end()) return it->second;
    if (auto it = profiles_.find(room_kind); it != profiles_.end()) return it->second;
    return default_;
}

}  // namespace roomwise::sim
