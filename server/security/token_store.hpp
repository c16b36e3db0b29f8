#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "security/access_policy.hpp"

namespace roomwise::security {

/// SHA-256 of `text` as 64 lower-case hex digits (what `printf %s TOKEN | sha256sum` prints).
[[nodiscard]] std::string sha256_hex(std::string_view text);

/// The users' (and robots') bearer tokens, from the tokens file:
///
///     tokens:
///       - name: alice
///         role: operator          # viewer | operator | robot
///         sha256: 9f86d08...      # SHA-256 of the token, hex (preferred), or
///       - name: dashboard
///         role: viewer
///         token: s3cret           # the token itself (hashed when loaded, never kept)
///       - name: fleet-a
///         role: robot
///         sha256: ...
///         robot_ids: [robot-*]    # robot tokens: ids they may use (default: the name)
///
/// Only digests are kept; a presented token is hashed and compared with every entry in
/// constant time.
class TokenStore {
public:
    /// Parses the file's text; `source` names it in errors ("tokens file 'x': entry 2: ...").
    static absl::StatusOr<TokenStore> parse(std::string_view yaml_text, std::string_view source);

    /// The principal a presented token stands for; nullopt when no entry matches.
    [[nodiscard]] std::optional<Principal> find(std::string_view token) const;

    [[nodiscard]] std::size_t size() const { return entries_.size(); }

private:
    struct Entry {
        std::array<unsigned char, 32> digest{};
        Principal principal;
    };
    std::vector<Entry> entries_;
};

/// The token of an HTTP `Authorization` header or gRPC `authorization` metadata value:
/// "Bearer <token>" (scheme case-insensitive). nullopt for any other form.
[[nodiscard]] std::optional<std::string_view> bearer_token(std::string_view header_value);

}  // namespace roomwise::security
