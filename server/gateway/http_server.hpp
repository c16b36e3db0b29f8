#pragma once

#include <functional>
#include <map>
#include <memory>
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

    HttpServer(const Gateway& gateway, std::string static_dir);
    ~HttpServer();
    HttpServer(const HttpServer&) = delete;
    HttpServer& operator=(const HttpServer&) = delete;

    /// Registers a GET handler for an exact path.
    void add_get(const std::string& path, Handler handler);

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
};

}  // namespace roomwise::gateway
