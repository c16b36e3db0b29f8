#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <thread>

namespace roomwise::db {

/// The channel migration 0009's triggers notify on; the payload is the writer's
/// application_name.
inline constexpr const char* kChangeChannel = "roomwise_changes";

/// `url` with the session's application_name set to `name` (a libpq URL gets a query
/// parameter, a keyword string a keyword), so this server's sessions sign their notifications.
[[nodiscard]] std::string with_application_name(const std::string& url, const std::string& name);

/// `prefix` plus this process's id and a random part: a name no other server's session has.
[[nodiscard]] std::string unique_session_name(const std::string& prefix);

/// Listens on kChangeChannel on a connection of its own (not a pooled one: LISTEN belongs to a
/// session) and calls `on_change` for every notification signed by a session other than
/// `own_name`, i.e. another server's committed write to tasks, doors in use or stations
/// (issue 19: the snapshot cache reloads at once instead of after --snapshot-max-age-ms).
/// A lost connection is reopened every `retry`; `on_change` is called once after a reconnect
/// too, since notifications sent meanwhile are lost. Runs a thread of its own; the destructor
/// stops it within `poll`.
class ChangeListener final {
public:
    struct Config {
        std::string url;       ///< libpq URL or keyword string
        std::string own_name;  ///< this server's application_name (with_application_name)
        std::chrono::milliseconds poll{200};
        std::chrono::milliseconds retry{1000};
    };

    ChangeListener(Config config, std::function<void()> on_change);
    ~ChangeListener();
    ChangeListener(const ChangeListener&) = delete;
    ChangeListener& operator=(const ChangeListener&) = delete;

    /// Notifications from other sessions passed to on_change so far.
    [[nodiscard]] std::uint64_t received() const { return received_.load(); }
    /// True once LISTEN is in force (for tests and logs).
    [[nodiscard]] bool listening() const { return listening_.load(); }

private:
    void run();

    Config config_;
    std::function<void()> on_change_;
    std::atomic<bool> stop_{false};
    std::atomic<bool> listening_{false};
    std::atomic<std::uint64_t> received_{0};
    std::thread thread_;
};

}  // namespace roomwise::db
