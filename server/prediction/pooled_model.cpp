#include "prediction/pooled_model.hpp"

#include <algorithm>
#include <cmath>

#include "domain/week_slot.hpp"
#include "prediction/concentration_estimate.hpp"
#include "prediction/shrinkage.hpp"

namespace roomwise::prediction {
namespace {
const std::string kNoGroup;
/// Groups of up to this many doors re-estimate their pseudo-count on every measurement.
constexpr long kEveryMeasurementUpTo = 32;
}  // namespace

UnitCounts PooledModel::by_dates(const Sums& s, double scale) {
    // One unit of evidence per date, with that date's share open.
    if (s.total <= 0.0) return {};
    const double current = s.date_total > 0.0 ? s.date_weight * s.date_opened / s.date_total : 0.0;
    return {scale * (s.finished_date_shares + current), scale * s.dates};
}

PooledModel::PooledModel(const PredictorConfig& config)
    : config_(config.pooled),
      prior_(config.prior_open),
      slots_per_day_(static_cast<int>(1440 / config.pooled.slot_length.count())),
      forgetting_(std::chrono::duration_cast<std::chrono::seconds>(config.pooled.half_life)) {}

void PooledModel::reset() {
    groups_.clear();
    doors_.clear();
    forgetting_.reset();
}

PooledModel::Place PooledModel::place_of(domain::Timestamp at) const {
    const auto slot = domain::week_slot_of(at, config_.slot_length);
    Place p;
    p.weekday_index = slot.iso_weekday - 1;
    p.cls = config_.working_days[static_cast<std::size_t>(p.weekday_index)] ? 0 : 1;
    p.slot = slot.slot;
    return p;
}

std::int64_t PooledModel::slot_key(domain::Timestamp at) const {
    const auto since = std::chrono::floor<std::chrono::seconds>(at.time_since_epoch()).count();
    const std::int64_t length =
        std::chrono::duration_cast<std::chrono::seconds>(config_.slot_length).count();
    return since >= 0 ? since / length : -((-since + length - 1) / length);
}

const std::string& PooledModel::group_of(domain::DoorId door) const {
    const auto it = config_.door_group.find(door);
    return it == config_.door_group.end() ? kNoGroup : it->second;
}

void PooledModel::rescale(double factor) {
    auto scale_all = [factor](std::vector<Sums>& v) {
        for (auto& s : v) {
            s.opened *= factor;
            s.total *= factor;
            s.dates *= factor;
            s.finished_date_shares *= factor;
            s.date_weight *= factor;
            s.date_opened *= factor;
            s.date_total *= factor;
        }
    };
    for (auto& [_, g] : groups_) {
        for (auto& u : g.door_dates) {
            u.opened *= factor;
            u.total *= factor;
        }
    }
    for (auto& [_, d] : doors_) {
        scale_all(d.by_class);
        scale_all(d.by_weekday);
    }
}

void PooledModel::observe(domain::DoorId door, domain::Timestamp at, bool open) {
    const double t_s = unix_seconds(at);
    const double w = forgetting_.weight(t_s, [this](double f) { rescale(f); });
    const Place p = place_of(at);
    const auto spd = static_cast<std::size_t>(slots_per_day_);
    const long date = static_cast<long>(std::floor(t_s / 86400.0));
    // Measurements arrive in time order (rebuild sorts them), so a new date closes the last.
    auto add = [w, open, date](Sums& s) {
        s.total += w;
        if (open) s.opened += w;
        if (date != s.last_date) {
            if (s.date_total > 0.0) {
                s.finished_date_shares += s.date_weight * s.date_opened / s.date_total;
            }
            s.date_weight = w;
            s.date_opened = s.date_total = 0.0;
            s.dates += w;
            s.last_date = date;
        }
        s.date_total += w;
        if (open) s.date_opened += w;
    };

    auto [git, g_new] = groups_.try_emplace(group_of(door));
    GroupState& g = git->second;
    if (g_new) {
        g.door_dates.resize(2 * spd);
        g.latest_s = t_s;
    }
    g.latest_s = std::max(g.latest_s, t_s);

    auto [dit, d_new] = doors_.try_emplace(door);
    DoorState& d = dit->second;
    if (d_new) {
        d.by_class.resize(2 * spd);
        d.by_weekday.resize(7 * spd);
        d.latest_s = t_s;
    }
    d.latest_s = std::max(d.latest_s, t_s);
    const auto cell = static_cast<std::size_t>(p.cls) * spd + static_cast<std::size_t>(p.slot);
    const UnitCounts before = by_dates(d.by_class[cell], 1.0);
    add(d.by_class[cell]);
    const UnitCounts after = by_dates(d.by_class[cell], 1.0);
    g.door_dates[cell].opened += after.opened - before.opened;
    g.door_dates[cell].total += after.total - before.total;
    add(d.by_weekday[static_cast<std::size_t>(p.weekday_index) * spd +
                     static_cast<std::size_t>(p.slot)]);
    if (d_new) g.doors.push_back(door);
    if (config_.estimate_pseudo_counts) estimate_pseudo_counts(g, d, p.cls);
}

void PooledModel::estimate_pseudo_counts(GroupState& g, DoorState& d, int cls) {
    const auto spd = static_cast<std::size_t>(slots_per_day_);
    const auto cls0 = static_cast<std::size_t>(cls) * spd;
    std::vector<std::vector<UnitCounts>> slots(spd);
    // The group's estimate reads every door of the group: in a large group, only every
    // doors-th measurement re-estimates it, so a measurement costs O(slots) on average.
    const auto n_doors = static_cast<long>(g.doors.size());
    const bool group_due = n_doors <= kEveryMeasurementUpTo || ++g.observations % n_doors == 0;
    if (group_due) {
        for (const auto id : g.doors) {
            const DoorState& other = doors_.at(id);
            const double sc = forgetting_.scale(other.latest_s);
            for (std::size_t s = 0; s < spd; ++s) {
                const Sums& c = other.by_class[cls0 + s];
                slots[s].push_back(by_dates(c, sc));
            }
        }
        g.door_k[static_cast<std::size_t>(cls)] =
            estimate_concentration(slots, config_.min_pseudo_count, config_.max_pseudo_count);
    }

    const double sd = forgetting_.scale(d.latest_s);
    for (auto& v : slots) v.clear();
    for (std::size_t w = 0; w < 7; ++w) {
        if ((config_.working_days[w] ? 0 : 1) != cls) continue;
        for (std::size_t s = 0; s < spd; ++s) {
            const Sums& c = d.by_weekday[w * spd + s];
            slots[s].push_back(by_dates(c, sd));
        }
    }
    d.weekday_k[static_cast<std::size_t>(cls)] =
        estimate_concentration(slots, config_.min_pseudo_count, config_.max_pseudo_count);
}

PooledModel::Estimate PooledModel::estimate(domain::DoorId door, domain::Timestamp at) const {
    const Place p = place_of(at);
    const auto spd = static_cast<std::size_t>(slots_per_day_);
    const auto class_cell =
        static_cast<std::size_t>(p.cls) * spd + static_cast<std::size_t>(p.slot);
    Estimate e{prior_, 0.0};
    const auto git = groups_.find(group_of(door));
    if (git == groups_.end()) return e;
    const GroupState& g = git->second;
    const double sg = forgetting_.scale(g.latest_s);
    // The group slot's prior: its two neighbouring slots (half weight each), and prior_open
    // where nothing near was measured. Not the class mean: a fleet that only measures 08-18
    // knows nothing about 22:00, and the daytime mean is a bad guess for the night.
    const auto cls0 = static_cast<std::size_t>(p.cls) * spd;
    const UnitCounts& before =
        g.door_dates[cls0 + (static_cast<std::size_t>(p.slot) + spd - 1) % spd];
    const UnitCounts& after = g.door_dates[cls0 + (static_cast<std::size_t>(p.slot) + 1) % spd];
    // Every count below is in dates (by_dates): ten measurements of one slot on one day are
    // one look at that day (a door's state lasts minutes), so a densely measured day does not
    // outweigh the other days; the pseudo-counts are estimated in the same unit.
    // The group's evidence is the sum of its doors' (door-dates).
    const double near = shrink(prior_, 1.0, 0.5 * sg * (before.opened + after.opened),
                               0.5 * sg * (before.total + after.total));
    const UnitCounts& gs = g.door_dates[class_cell];
    e.p = shrink(near, config_.group_pseudo_count, sg * gs.opened, sg * gs.total);
    const auto ci = static_cast<std::size_t>(p.cls);
    const double k_door = g.door_k[ci].value_or(config_.door_pseudo_count);
    // A door never seen knows its group only as well as the group's doors resemble each other.
    e.n_eff = std::min(k_door, sg * gs.total);

    const auto dit = doors_.find(door);
    if (dit == doors_.end()) return e;
    const DoorState& d = dit->second;
    const double sd = forgetting_.scale(d.latest_s);
    const UnitCounts dc = by_dates(d.by_class[class_cell], sd);
    const double k_weekday = d.weekday_k[ci].value_or(config_.weekday_pseudo_count);
    const double p_class = shrink(e.p, k_door, dc.opened, dc.total);
    const UnitCounts dw = by_dates(d.by_weekday[static_cast<std::size_t>(p.weekday_index) * spd +
                                                static_cast<std::size_t>(p.slot)],
                                   sd);
    e.p = shrink(p_class, k_weekday, dw.opened, dw.total);
    // Evidence behind the estimate: the weekday's own dates plus what the shared profile
    // contributes, at most the weight the prior chain gives it.
    e.n_eff = dw.total + std::min(k_weekday, dc.total + e.n_eff);
    return e;
}

double PooledModel::p_open(domain::DoorId door, domain::Timestamp at) const {
    return estimate(door, at).p;
}

double PooledModel::uncertainty(domain::DoorId door, domain::Timestamp at) const {
    const Estimate e = estimate(door, at);
    return estimate_sd(e.p, e.n_eff);
}

}  // namespace roomwise::prediction
