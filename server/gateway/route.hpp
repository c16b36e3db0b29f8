#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace roomwise::gateway {

/// One REST route from a google.api.http rule: verb + path template, e.g.
/// POST /v1/tasks/{id}:cancel. Pure: no HTTP or protobuf types.
class Route {
public:
    /// Parses a template such as "/v1/tasks/{id}:cancel". Variables are single segments.
    static std::optional<Route> parse(std::string verb, std::string_view path_template);

    /// Matches a request path; on success returns the variable bindings.
    [[nodiscard]] std::optional<std::map<std::string, std::string>> match(
        std::string_view path) const;

    [[nodiscard]] const std::string& verb() const { return verb_; }
    [[nodiscard]] const std::string& path_template() const { return template_; }
    [[nodiscard]] const std::vector<std::string>& variables() const { return variables_; }

private:
    struct Segment {
        bool variable = false;
        std::string text;  ///< literal text or variable name
    };
    std::string verb_;
    std::string template_;
    std::vector<Segment> segments_;
    std::string custom_verb_;  ///< the ":cancel" suffix, without the colon
    std::vector<std::string> variables_;
};

}  // namespace roomwise::gateway
