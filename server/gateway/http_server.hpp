#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "gateway/gateway.hpp"

namespace httplib {
class Server;
}

namespace roomwise::gateway {

/// The HTTP listener: the REST gateway under /v1, /openapi.json, operation endpoints registered
/// by the app (/livez, /readyz, /metrics, ...) and the dashboard's static files at /.
class HttpServer {
public:
    using Handler = std::function<HttpResponse(const HttpRequest&)>;
    /// Decides whether a request may go on: nullopt, or the response refusing it.
    using Admit = std::function<std::optional<HttpResponse>(const HttpRequest&)>;

    /// PEM files of the server's certificate and key: the listener speaks HTTPS.
    struct Tls {
        std::string cert_path;
        std::string key_path;
    };

    /// `tls`: serve HTTPS (httplib's SSLServer over OpenSSL); check valid() before start().
    HttpServer(const Gateway& gateway, std::string static_dir, std::optional<Tls> tls = std::nullopt);

    /// False when the TLS certificate or key could not be loaded.
    [[nodiscard]] bool valid() const;
    ~HttpServer();
    HttpServer(const HttpServer&) = delete;
    HttpServer& operator=(const HttpServer&) = delete;

    /// Registers a GET handler for an exact path.
    void add_get(const std::string& path, Handler handler);

    /// Registers a Server-Sent Events stream (text/event-stream) at an exact GET path: every
    /// `period` (wall time) each client gets one `data:` event with `snapshot()` (one line of
    /// JSON, no newlines). At most `max_clients` streams are open at once (all streams of this
    /// server together); a client beyond that gets a 429 AIP-193 error. Streams end when the
    /// client goes away or the server stops. `snapshot` is called from the serving threads.
    /// `admit` (if set) may refuse a client before its stream opens (authentication).
    void add_event_stream(const std::string& path, std::function<std::string()> snapshot,
                          std::chrono::milliseconds period, std::size_t max_clients,
                          Admit admit = {});

    /// Event streams open right now.
    [[nodiscard]] std::size_t open_streams() const { return open_streams_.load(); }

    /// Binds host:port and serves on a background thread. Returns false when binding fails.
    bool start(const std::string& host, int port);
    void stop();
    [[nodiscard]] int port() const { return port_; }

private:
    const Gateway& gateway_;
    std::string static_dir_;
    std::unique_ptr<httplib::Server> server_;
    std::thread thread_;
    int port_ = 0;

    std::atomic<std::size_t> open_streams_{0};
    std::atomic<bool> stopping_{false};
    std::mutex stop_mu_;
    std::condition_variable stop_cv_;  ///< wakes event streams waiting for their next tick
};

}  // namespace roomwise::gateway
