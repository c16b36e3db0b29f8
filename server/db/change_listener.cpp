#include "db/change_listener.hpp"

#include <libpq-fe.h>
#include <poll.h>

#include <unistd.h>

#include <cstdio>
#include <memory>
#include <random>
#include <string_view>

#include "db/connection.hpp"
#include "db/errors.hpp"

namespace roomwise::db {
namespace {

// LISTEN cannot be prepared: it runs as a script (PQexec). The channel is a fixed identifier.
constexpr const char* kListen = "LISTEN roomwise_changes";

bool is_url(std::string_view url) {
    return url.starts_with("postgresql://") || url.starts_with("postgres://");
}

}  // namespace

std::string with_application_name(const std::string& url, const std::string& name) {
    if (is_url(url)) {
        return url + (url.find('?') == std::string::npos ? "?" : "&") + "application_name=" + name;
    }
    return url + (url.empty() ? "" : " ") + "application_name=" + name;
}

std::string unique_session_name(const std::string& prefix) {
    std::random_device rd;
    char tail[32];
    std::snprintf(tail, sizeof tail, "-%d-%08x", static_cast<int>(getpid()), rd());
    return prefix + tail;
}

ChangeListener::ChangeListener(Config config, std::function<void()> on_change)
    : config_(std::move(config)), on_change_(std::move(on_change)), thread_([this] { run(); }) {}

ChangeListener::~ChangeListener() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
}

void ChangeListener::run() {
    bool reconnected = false;
    while (!stop_) {
        std::unique_ptr<Connection> conn;
        try {
            conn = Connection::connect(config_.url);
            conn->exec_script("listen", kListen);
        } catch (const std::exception&) {
            // The database is away (DatabaseUnavailable) or refused LISTEN: try again later;
            // meanwhile snapshots age out after --snapshot-max-age-ms as before.
            listening_ = false;
            for (auto waited = std::chrono::milliseconds(0); waited < config_.retry && !stop_;
                 waited += config_.poll) {
                std::this_thread::sleep_for(config_.poll);
            }
            reconnected = true;
            continue;
        }
        listening_ = true;
        if (reconnected) on_change_();  // whatever was sent while we were away
        PGconn* pg = conn->raw();
        while (!stop_ && conn->is_ok()) {
            pollfd fd{PQsocket(pg), POLLIN, 0};
            const int ready = ::poll(&fd, 1, static_cast<int>(config_.poll.count()));
            if (ready < 0) continue;  // EINTR
            if (ready > 0 && PQconsumeInput(pg) == 0) break;  // connection lost
            bool changed = false;
            while (PGnotify* n = PQnotifies(pg)) {
                if (config_.own_name != n->extra) {
                    changed = true;
                    received_.fetch_add(1);
                }
                PQfreemem(n);
            }
            if (changed) on_change_();
        }
        listening_ = false;
        reconnected = true;
    }
}

}  // namespace roomwise::db
