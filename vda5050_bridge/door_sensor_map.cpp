#include "vda5050_bridge/door_sensor_map.hpp"

#include <yaml-cpp/yaml.h>

#include "absl/strings/str_cat.h"
#include "vda5050_bridge/topics.hpp"

namespace roomwise::vda5050 {
namespace {

// A YAML scalar as JSON: true/false, a number, or the string.
nlohmann::json scalar_json(const YAML::Node& n) {
    const auto& s = n.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
    try {
        std::size_t used = 0;
        const double d = std::stod(s, &used);
        if (used == s.size()) return d;
    } catch (const std::exception&) {
        // not a number: a string
    }
    return s;
}

bool same_value(const nlohmann::json& a, const nlohmann::json& b) {
    if (a.is_number() && b.is_number()) return a.get<double>() == b.get<double>();
    return a == b;
}

bool same_kind(const nlohmann::json& a, const nlohmann::json& b) {
    return (a.is_boolean() && b.is_boolean()) || (a.is_number() && b.is_number()) ||
           (a.is_string() && b.is_string());
}

}  // namespace

absl::StatusOr<std::vector<DoorSensorMapping>> parse_door_sensor_map(
    const std::string& yaml_text, const std::set<int>& known_doors) {
    YAML::Node root;
    try {
        root = YAML::Load(yaml_text);
    } catch (const YAML::Exception& e) {
        return absl::InvalidArgumentError(absl::StrCat("door sensor map is not YAML: ", e.what()));
    }
    if (!root.IsMap() || !root["sensors"] || !root["sensors"].IsSequence()) {
        return absl::InvalidArgumentError("door sensor map needs a list 'sensors'");
    }
    std::vector<DoorSensorMapping> out;
    std::set<std::string> topics;
    std::size_t i = 0;
    for (const auto& e : root["sensors"]) {
        const auto where = absl::StrCat("sensors[", i++, "]");
        if (!e.IsMap()) return absl::InvalidArgumentError(absl::StrCat(where, " is not a map"));
        DoorSensorMapping m;
        try {
            if (!e["topic"] || !e["door_id"])
                return absl::InvalidArgumentError(absl::StrCat(where, " needs topic and door_id"));
            m.topic = e["topic"].as<std::string>();
            m.door_id = e["door_id"].as<int>();
            if (e["field"]) m.field = e["field"].as<std::string>();
            if (e["open_when"]) m.open_when = scalar_json(e["open_when"]);
        } catch (const YAML::Exception& ex) {
            return absl::InvalidArgumentError(absl::StrCat(where, ": ", ex.what()));
        }
        if (m.topic.empty() || m.topic.find_first_of("+#") != std::string::npos) {
            return absl::InvalidArgumentError(
                absl::StrCat(where, ".topic '", m.topic, "' must be one topic, no wildcards"));
        }
        if (known_doors.count(m.door_id) == 0) {
            return absl::InvalidArgumentError(
                absl::StrCat(where, ".door_id ", m.door_id, " is no door of the building"));
        }
        if (m.field.empty())
            return absl::InvalidArgumentError(absl::StrCat(where, ".field is empty"));
        if (!topics.insert(m.topic).second) {
            return absl::InvalidArgumentError(
                absl::StrCat(where, ".topic '", m.topic, "' is mapped twice"));
        }
        out.push_back(std::move(m));
    }
    return out;
}

DoorSensorReader::DoorSensorReader(std::vector<DoorSensorMapping> mappings,
                                   std::chrono::seconds remeasure_after, DecoderLimits limits)
    : remeasure_after_(remeasure_after), limits_(limits) {
    for (auto& m : mappings) by_topic_.emplace(m.topic, std::move(m));
}

std::vector<std::string> DoorSensorReader::topics() const {
    std::vector<std::string> out;
    for (const auto& [t, m] : by_topic_) out.push_back(t);
    return out;
}

std::variant<std::optional<agent::DoorObservation>, Rejection> DoorSensorReader::on_message(
    const std::string& topic, std::string_view payload, domain::Timestamp now) {
    auto it = by_topic_.find(topic);
    if (it == by_topic_.end()) return std::optional<agent::DoorObservation>{};
    const auto& m = it->second;
    if (payload.size() > limits_.max_payload_bytes) {
        return Rejection{RejectReason::kTooLarge,
                         absl::StrCat(topic, ": payload of ", payload.size(), " bytes")};
    }
    bool too_deep = false;
    const int max_depth = limits_.max_depth;
    nlohmann::json::parser_callback_t guard =
        [&too_deep, max_depth](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
            if (depth > max_depth) too_deep = true;
            return !too_deep;
        };
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(payload.begin(), payload.end(), guard);
    } catch (const nlohmann::json::exception& e) {
        return Rejection{RejectReason::kNotJson,
                         absl::StrCat(printable(topic), ": not JSON: ", printable(e.what()))};
    }
    if (too_deep)
        return Rejection{RejectReason::kTooDeep, absl::StrCat(topic, ": nested too deep")};
    if (!doc.is_object() || !doc.contains(m.field)) {
        return Rejection{RejectReason::kSchema, absl::StrCat(topic, ": no field '", m.field, "'")};
    }
    const auto& value = doc[m.field];
    if (!same_kind(value, m.open_when)) {
        return Rejection{
            RejectReason::kSchema,
            absl::StrCat(
                topic, ": field '", m.field, "' is ",
                printable(value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)),
                ", not of the type of ", m.open_when.dump())};
    }
    const bool open = same_value(value, m.open_when);
    auto& last = last_[topic];
    const bool first = last.at == domain::Timestamp{};
    if (!first && last.open == open && now - last.at < remeasure_after_)
        return std::optional<agent::DoorObservation>{};
    last = Last{open, now};
    return std::optional<agent::DoorObservation>{agent::DoorObservation{m.door_id, now, open}};
}

}  // namespace roomwise::vda5050
