#include "security/token_store.hpp"

#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <set>

#include "absl/strings/str_cat.h"

namespace roomwise::security {
namespace {

std::array<unsigned char, 32> sha256(std::string_view text) {
    std::array<unsigned char, 32> out{};
    unsigned int len = 0;
    EVP_Digest(text.data(), text.size(), out.data(), &len, EVP_sha256(), nullptr);
    return out;
}

std::optional<std::array<unsigned char, 32>> from_hex(std::string_view hex) {
    if (hex.size() != 64) return std::nullopt;
    std::array<unsigned char, 32> out{};
    auto nibble = [](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
    };
    for (std::size_t i = 0; i < 32; ++i) {
        const int hi = nibble(hex[2 * i]);
        const int lo = nibble(hex[2 * i + 1]);
        if (hi < 0 || lo < 0) return std::nullopt;
        out[i] = static_cast<unsigned char>(hi * 16 + lo);
    }
    return out;
}

}  // namespace

std::string sha256_hex(std::string_view text) {
    static const char* kHex = "0123456789abcdef";
    std::string out;
    for (unsigned char b : sha256(text)) {
        out += kHex[b >> 4];
        out += kHex[b & 15];
    }
    return out;
}

absl::StatusOr<TokenStore> TokenStore::parse(std::string_view yaml_text, std::string_view source) {
    const auto where = absl::StrCat("tokens file '", std::string(source), "'");
    YAML::Node root;
    try {
        root = YAML::Load(std::string(yaml_text));
    } catch (const YAML::Exception& e) {
        return absl::InvalidArgumentError(absl::StrCat(where, ": ", e.what()));
    }
    if (!root.IsMap() || !root["tokens"] || !root["tokens"].IsSequence()) {
        return absl::InvalidArgumentError(
            absl::StrCat(where, ": expected a mapping with a 'tokens' list"));
    }
    TokenStore store;
    std::set<std::string> names;
    int index = 0;
    for (const auto& node : root["tokens"]) {
        ++index;
        const auto entry = absl::StrCat(where, ": entry ", index);
        if (!node.IsMap())
            return absl::InvalidArgumentError(absl::StrCat(entry, ": expected a mapping"));
        for (const auto& kv : node) {
            const auto key = kv.first.as<std::string>();
            if (key != "name" && key != "role" && key != "sha256" && key != "token" &&
                key != "robot_ids") {
                return absl::InvalidArgumentError(absl::StrCat(entry, ": unknown key '", key, "'"));
            }
        }
        Entry e;
        try {
            e.principal.name = node["name"] ? node["name"].as<std::string>() : "";
            if (e.principal.name.empty()) {
                return absl::InvalidArgumentError(absl::StrCat(entry, ": 'name' is missing"));
            }
            if (!names.insert(e.principal.name).second) {
                return absl::InvalidArgumentError(
                    absl::StrCat(entry, ": name '", e.principal.name, "' is used twice"));
            }
            const auto role_text = node["role"] ? node["role"].as<std::string>() : "";
            const auto role = parse_role(role_text);
            if (!role) {
                return absl::InvalidArgumentError(
                    absl::StrCat(entry, " (", e.principal.name, "): invalid role '", role_text,
                                 "': expected viewer, operator or robot"));
            }
            e.principal.role = *role;
            if (node["sha256"] && node["token"]) {
                return absl::InvalidArgumentError(absl::StrCat(
                    entry, " (", e.principal.name, "): give either 'sha256' or 'token', not both"));
            }
            if (node["sha256"]) {
                const auto hex = node["sha256"].as<std::string>();
                auto digest = from_hex(hex);
                if (!digest) {
                    return absl::InvalidArgumentError(absl::StrCat(
                        entry, " (", e.principal.name, "): 'sha256' must be 64 hex digits, got '",
                        hex.substr(0, 70), "'"));
                }
                e.digest = *digest;
            } else if (node["token"]) {
                const auto token = node["token"].as<std::string>();
                if (token.size() < 16) {
                    return absl::InvalidArgumentError(absl::StrCat(
                        entry, " (", e.principal.name,
                        "): a token needs at least 16 characters, got ", token.size()));
                }
                e.digest = sha256(token);
            } else {
                return absl::InvalidArgumentError(absl::StrCat(
                    entry, " (", e.principal.name, "): 'sha256' or 'token' is missing"));
            }
            if (node["robot_ids"]) {
                if (e.principal.role != Role::kRobot) {
                    return absl::InvalidArgumentError(absl::StrCat(
                        entry, " (", e.principal.name, "): 'robot_ids' is for robot tokens only"));
                }
                if (!node["robot_ids"].IsSequence()) {
                    return absl::InvalidArgumentError(absl::StrCat(
                        entry, " (", e.principal.name, "): 'robot_ids' must be a list"));
                }
                for (const auto& id : node["robot_ids"]) {
                    e.principal.robot_ids.push_back(id.as<std::string>());
                }
            } else if (e.principal.role == Role::kRobot) {
                e.principal.robot_ids.push_back(e.principal.name);
            }
        } catch (const YAML::Exception& ex) {
            return absl::InvalidArgumentError(absl::StrCat(entry, ": ", ex.what()));
        }
        store.entries_.push_back(std::move(e));
    }
    return store;
}

std::optional<Principal> TokenStore::find(std::string_view token) const {
    const auto digest = sha256(token);
    // Every entry is compared (no early exit), each in constant time: the answer's timing
    // does not depend on how much of a digest matched or which entry it was.
    const Entry* match = nullptr;
    for (const auto& e : entries_) {
        if (CRYPTO_memcmp(e.digest.data(), digest.data(), digest.size()) == 0) match = &e;
    }
    if (match == nullptr) return std::nullopt;
    return match->principal;
}

std::optional<std::string_view> bearer_token(std::string_view value) {
    constexpr std::string_view kScheme = "bearer ";
    if (value.size() <= kScheme.size()) return std::nullopt;
    for (std::size_t i = 0; i < kScheme.size(); ++i) {
        if (std::tolower(static_cast<unsigned char>(value[i])) != kScheme[i]) return std::nullopt;
    }
    auto token = value.substr(kScheme.size());
    while (!token.empty() && token.front() == ' ') token.remove_prefix(1);
    while (!token.empty() && (token.back() == ' ' || token.back() == '\r')) token.remove_suffix(1);
    if (token.empty()) return std::nullopt;
    return token;
}

}  // namespace roomwise::security
