#include "allocator/door_outlook.hpp"

#include <algorithm>
#include <cmath>

namespace roomwise::allocator {
namespace {

domain::Duration seconds(double s) {
    return std::chrono::duration_cast<domain::Duration>(domain::Seconds(s));
}

}  // namespace

DoorOutlook::DoorOutlook(domain::Timestamp now, const domain::OpenPossibilityLookup& lookup,
                         std::span<const domain::DoorState> doors, OutlookConfig config,
                         bool informed)
    : now_(now), lookup_(lookup), config_(config), informed_(informed),
      base_(now - std::chrono::duration_cast<domain::Duration>(
                      domain::Seconds(std::fmod(
                          domain::Seconds(now.time_since_epoch()).count(), config.step_s)))),
      sample_count_(static_cast<std::size_t>(std::ceil(config.horizon_s / config.step_s)) + 2) {
    if (!informed_ || config_.observation_hold_s <= 0.0) return;
    for (const auto& d : doors) {
        if (d.last_update && d.open && *d.last_update <= now) {
            seen_.emplace(d.door.id, Seen{*d.last_update, *d.open});
        }
    }
}

domain::Timestamp DoorOutlook::sample_time(std::size_t k) const {
    return base_ + seconds(config_.step_s * static_cast<double>(k));
}

domain::Timestamp DoorOutlook::horizon_end() const { return now_ + seconds(config_.horizon_s); }

double DoorOutlook::faded(domain::DoorId door, domain::Timestamp at, double p) const {
    const auto it = seen_.find(door);
    if (it == seen_.end()) return p;
    const double age_s = domain::Seconds(at - it->second.at).count();
    if (age_s >= config_.observation_hold_s) return p;
    return it->second.open ? 1.0 : 0.0;
}

double DoorOutlook::p_open(domain::DoorId door, domain::Timestamp at,
                           domain::Duration half_width) const {
    if (!informed_) return 0.5;
    return faded(door, at, lookup_.possibility_around(door, at, half_width));
}

const std::vector<double>& DoorOutlook::samples(domain::DoorId door) const {
    auto [it, inserted] = samples_.try_emplace(door);
    if (inserted) {
        it->second.reserve(sample_count_);
        for (std::size_t k = 0; k < sample_count_; ++k) {
            // Sample k holds for [t_k, t_k + step); the first one starts before now, so it is
            // taken at now: a measurement made since t_0 counts (for a predictor that keeps
            // fresh observations, such as persistence), what was before now does not matter.
            const auto t = std::max(sample_time(k), now_);
            it->second.push_back(informed_ ? faded(door, t, lookup_.possibility(door, t)) : 0.5);
        }
    }
    return it->second;
}

std::optional<domain::Timestamp> DoorOutlook::next_good(domain::DoorId door,
                                                        domain::Timestamp at) const {
    return next_at_least(door, at, config_.good_p);
}

std::optional<domain::Timestamp> DoorOutlook::next_at_least(domain::DoorId door,
                                                            domain::Timestamp at,
                                                            double p_min) const {
    const auto& s = samples(door);
    at = std::max(at, now_);
    // Sample k holds for [t_k, t_k + step): `at` itself is good if its own sample is.
    const auto first = static_cast<std::size_t>(
        std::floor(domain::Seconds(at - base_).count() / config_.step_s));
    for (std::size_t k = first; k < s.size(); ++k) {
        if (s[k] >= p_min) return k == first ? at : sample_time(k);
    }
    return std::nullopt;
}

double DoorOutlook::max_p(domain::DoorId door) const {
    const auto& s = samples(door);
    return s.empty() ? 0.0 : *std::max_element(s.begin(), s.end());
}

std::vector<OpenWindow> DoorOutlook::windows(domain::DoorId door) const {
    const auto& s = samples(door);
    std::vector<OpenWindow> out;
    for (std::size_t k = 0; k < s.size(); ++k) {
        if (s[k] < config_.good_p) continue;
        if (!out.empty() && out.back().end == sample_time(k)) {
            out.back().end = sample_time(k + 1);
        } else {
            out.push_back(OpenWindow{sample_time(k), sample_time(k + 1)});
        }
    }
    return out;
}

}  // namespace roomwise::allocator
