#pragma once

// Internal to roomwise_world: typed access to YAML fields with errors that name the file, the
// field and the offending value. yaml-cpp throws; these helpers turn that into values.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"

namespace roomwise::world::detail {

/// Where a node sits, for messages: "building.yaml: doors[2].x".
struct FieldPath {
    std::string file;
    std::string field;

    [[nodiscard]] FieldPath child(const std::string& key) const {
        return {file, field.empty() ? std::string(key) : absl::StrCat(field, ".", key)};
    }
    [[nodiscard]] FieldPath index(std::size_t i) const {
        return {file, absl::StrCat(field, "[", i, "]")};
    }
    [[nodiscard]] std::string str() const { return absl::StrCat(file, ": ", field); }
};

[[nodiscard]] inline std::string show(const YAML::Node& n) {
    if (!n.IsDefined() || n.IsNull()) return "null";
    if (n.IsScalar()) return absl::StrCat("'", n.Scalar(), "'");
    if (n.IsSequence()) return "a list";
    return "a map";
}

template <typename T>
[[nodiscard]] absl::StatusOr<T> as(const YAML::Node& n, const FieldPath& at, const std::string& type) {
    if (!n.IsDefined() || n.IsNull()) {
        return absl::InvalidArgumentError(absl::StrCat(at.str(), ": missing (", type, " expected)"));
    }
    if (!n.IsScalar()) {
        return absl::InvalidArgumentError(
            absl::StrCat(at.str(), ": expected ", type, ", got ", show(n)));
    }
    try {
        return n.as<T>();
    } catch (const YAML::Exception&) {
        return absl::InvalidArgumentError(
            absl::StrCat(at.str(), ": expected ", type, ", got ", show(n)));
    }
}

[[nodiscard]] inline absl::StatusOr<double> get_double(const YAML::Node& map, const FieldPath& at,
                                                       const std::string& key) {
    return as<double>(map[key], at.child(key), "a number");
}
[[nodiscard]] inline absl::StatusOr<int> get_int(const YAML::Node& map, const FieldPath& at,
                                                 const std::string& key) {
    return as<int>(map[key], at.child(key), "an integer");
}
[[nodiscard]] inline absl::StatusOr<std::string> get_string(const YAML::Node& map,
                                                            const FieldPath& at,
                                                            const std::string& key) {
    return as<std::string>(map[key], at.child(key), "a string");
}
[[nodiscard]] inline bool has(const YAML::Node& map, const std::string& key) {
    const auto n = map[key];
    return n.IsDefined() && !n.IsNull();
}

/// Parses a YAML file; a missing file, a directory, a read error or a syntax error becomes an
/// error naming the file.
[[nodiscard]] inline absl::StatusOr<YAML::Node> load_yaml_file(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        // yaml-cpp would open it and throw std::ios_failure from the first read.
        return absl::InvalidArgumentError(absl::StrCat(path, ": is a directory, not a YAML file"));
    }
    try {
        return YAML::LoadFile(path);
    } catch (const YAML::BadFile&) {
        return absl::NotFoundError(absl::StrCat(path, ": cannot open file"));
    } catch (const YAML::Exception& e) {
        return absl::InvalidArgumentError(absl::StrCat(path, ": malformed YAML: ", e.what()));
    } catch (const std::exception& e) {  // e.g. std::ios_failure from a read error
        return absl::InvalidArgumentError(absl::StrCat(path, ": cannot read: ", e.what()));
    }
}

}  // namespace roomwise::world::detail

#define ROOMWISE_ASSIGN_OR_RETURN_IMPL(tmp, lhs, expr) \
    auto tmp = (expr);                                  \
    if (!tmp.ok()) return tmp.status();                 \
    lhs = std::move(*tmp)
#define ROOMWISE_CONCAT_INNER(a, b) a##b
#define ROOMWISE_CONCAT(a, b) ROOMWISE_CONCAT_INNER(a, b)
/// `ROOMWISE_ASSIGN_OR_RETURN(auto x, f());` returns f()'s status when it is not ok.
#define ROOMWISE_ASSIGN_OR_RETURN(lhs, expr) \
    ROOMWISE_ASSIGN_OR_RETURN_IMPL(ROOMWISE_CONCAT(status_or_, __LINE__), lhs, expr)
