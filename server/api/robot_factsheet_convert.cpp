#include "api/robot_factsheet_convert.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "api/convert.hpp"
#include "api/request_validation.hpp"

namespace roomwise::api {
namespace {

absl::string_view sv(std::string_view s) { return {s.data(), s.size()}; }

absl::Status check_amount(bool has, double v, std::string_view field, std::string_view name) {
    if (has && (!std::isfinite(v) || v < 0.0)) {
        return absl::InvalidArgumentError(
            absl::StrCat(sv(field), ".", sv(name), " must be finite and >= 0, got ", v));
    }
    return absl::OkStatus();
}

template <typename List>
absl::Status check_list(const List& list, std::string_view field, std::string_view name) {
    const std::string where = absl::StrCat(sv(field), ".", sv(name));
    if (static_cast<std::size_t>(list.size()) > kMaxFactsheetListEntries) {
        return absl::InvalidArgumentError(absl::StrCat(where, " holds ", list.size(),
                                                       " entries; at most ",
                                                       kMaxFactsheetListEntries, " are allowed"));
    }
    for (int i = 0; i < list.size(); ++i) {
        if (auto st = validate_text(list.Get(i), absl::StrCat(where, "[", i, "]"),
                                    kMaxFactsheetTextBytes);
            !st.ok()) {
            return st;
        }
    }
    return absl::OkStatus();
}

template <typename List>
std::vector<std::string> strings(const List& list) {
    return std::vector<std::string>(list.begin(), list.end());
}

}  // namespace

absl::Status validate_factsheet(const v1::RobotFactsheet& f, std::string_view field) {
    const std::pair<const std::string*, const char*> texts[] = {
        {&f.protocol(), "protocol"},
        {&f.protocol_version(), "protocol_version"},
        {&f.manufacturer(), "manufacturer"},
        {&f.serial_number(), "serial_number"},
        {&f.series_name(), "series_name"},
        {&f.series_description(), "series_description"},
        {&f.agv_kinematic(), "agv_kinematic"},
        {&f.agv_class(), "agv_class"}};
    for (const auto& [text, name] : texts) {
        if (auto st = validate_text(*text, absl::StrCat(sv(field), ".", name),
                                    kMaxFactsheetTextBytes);
            !st.ok()) {
            return st;
        }
    }
    if (auto st = check_amount(f.has_max_speed_mps(), f.max_speed_mps(), field, "max_speed_mps");
        !st.ok()) {
        return st;
    }
    if (auto st = check_amount(f.has_max_load_kg(), f.max_load_kg(), field, "max_load_kg");
        !st.ok()) {
        return st;
    }
    if (auto st = check_list(f.localization_types(), field, "localization_types"); !st.ok()) {
        return st;
    }
    if (auto st = check_list(f.navigation_types(), field, "navigation_types"); !st.ok()) return st;
    return check_list(f.supported_actions(), field, "supported_actions");
}

domain::RobotFactsheet factsheet_from_proto(const v1::RobotFactsheet& f) {
    domain::RobotFactsheet d;
    d.protocol = f.protocol();
    d.protocol_version = f.protocol_version();
    d.manufacturer = f.manufacturer();
    d.serial_number = f.serial_number();
    d.series_name = f.series_name();
    d.series_description = f.series_description();
    d.agv_kinematic = f.agv_kinematic();
    d.agv_class = f.agv_class();
    if (f.has_max_speed_mps()) d.max_speed_mps = f.max_speed_mps();
    if (f.has_max_load_kg()) d.max_load_kg = f.max_load_kg();
    d.localization_types = strings(f.localization_types());
    d.navigation_types = strings(f.navigation_types());
    d.supported_actions = strings(f.supported_actions());
    return d;
}

void to_proto(const domain::RobotFactsheet& f, v1::RobotFactsheet* o) {
    o->set_protocol(f.protocol);
    o->set_protocol_version(f.protocol_version);
    o->set_manufacturer(f.manufacturer);
    o->set_serial_number(f.serial_number);
    o->set_series_name(f.series_name);
    o->set_series_description(f.series_description);
    o->set_agv_kinematic(f.agv_kinematic);
    o->set_agv_class(f.agv_class);
    if (f.max_speed_mps) o->set_max_speed_mps(*f.max_speed_mps);
    if (f.max_load_kg) o->set_max_load_kg(*f.max_load_kg);
    for (const auto& s : f.localization_types) o->add_localization_types(s);
    for (const auto& s : f.navigation_types) o->add_navigation_types(s);
    for (const auto& s : f.supported_actions) o->add_supported_actions(s);
    to_proto(f.received_at, o->mutable_received_at());
}

}  // namespace roomwise::api
