#include "vda5050_bridge/topics.hpp"

#include <array>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "vda5050_bridge/version.hpp"

namespace roomwise::vda5050 {
namespace {

constexpr std::array kAll = {Topic::kOrder,         Topic::kInstantActions, Topic::kState,
                             Topic::kVisualization, Topic::kConnection,     Topic::kFactsheet};

}  // namespace

const char* topic_suffix(Topic t) {
    switch (t) {
        case Topic::kOrder:
            return "order";
        case Topic::kInstantActions:
            return "instantActions";
        case Topic::kState:
            return "state";
        case Topic::kVisualization:
            return "visualization";
        case Topic::kConnection:
            return "connection";
        case Topic::kFactsheet:
            return "factsheet";
    }
    return "?";
}

TopicRules topic_rules(Topic t) {
    switch (t) {
        case Topic::kConnection:
            return {1, true};
        case Topic::kFactsheet:
            return {0, true};
        default:
            return {0, false};
    }
}

std::string topic_name(const VehicleId& v, Topic t) {
    return absl::StrCat(v.interface_name, "/", kMajorVersion, "/", v.manufacturer, "/",
                        v.serial_number, "/", topic_suffix(t));
}

std::optional<ParsedTopic> parse_topic(std::string_view name) {
    const std::vector<std::string> parts = absl::StrSplit(std::string(name), '/');
    if (parts.size() != 5 || parts[1] != kMajorVersion) return std::nullopt;
    for (const auto& p : parts) {
        if (p.empty()) return std::nullopt;
    }
    for (auto t : kAll) {
        if (parts[4] == topic_suffix(t)) {
            return ParsedTopic{{parts[0], parts[2], parts[3]}, t};
        }
    }
    return std::nullopt;
}

absl::Status check_topic_level(std::string_view field, std::string_view value) {
    const std::string f(field);
    const std::string v(value);
    if (v.empty()) return absl::InvalidArgumentError(absl::StrCat(f, " is empty"));
    if (value.find_first_of(std::string_view("/+#\0", 4)) != std::string_view::npos) {
        return absl::InvalidArgumentError(absl::StrCat(
            f, " '", v, "' contains '/', '+', '#' or NUL (not allowed in a topic level)"));
    }
    return absl::OkStatus();
}

}  // namespace roomwise::vda5050
