#include "gateway/http_server.hpp"

#include <httplib.h>

#include <algorithm>
#include <cctype>
#include <memory>

#include "gateway/query_string.hpp"

namespace roomwise::gateway {
namespace {

/// Worker threads: ordinary requests plus up to kMaxStreamThreads long-lived event streams.
constexpr std::size_t kMaxStreamThreads = 16;
constexpr std::size_t kWorkerThreads = 8 + kMaxStreamThreads;

HttpRequest from_httplib(const httplib::Request& r) {
    HttpRequest out;
    out.method = r.method;
    out.path = r.path;
    // Query parameters come from the URL only: httplib also folds a form-encoded body into
    // `params`, and a JSON body sent with curl's default content type must not become one.
    // Parsed here, not by httplib, which cuts a value at its second '=' ("a=b=c" gave "c").
    if (auto q = r.target.find('?'); q != std::string::npos) {
        if (auto params = parse_query_string(std::string_view(r.target).substr(q + 1))) {
            out.query = std::move(*params);
        } else {
            out.query_malformed = true;
        }
    }
    out.body = r.body;
    out.remote_address = r.remote_addr;
    for (const auto& [k, v] : r.headers) {
        std::string lower = k;
        for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        out.headers[lower] = v;
    }
    return out;
}

void to_httplib(const HttpResponse& in, httplib::Response& out) {
    out.status = in.status;
    for (const auto& [k, v] : in.headers) out.set_header(k, v);
    out.set_content(in.body, in.content_type.c_str());
}

}  // namespace

HttpServer::HttpServer(const Gateway& gateway, std::string static_dir, std::optional<Tls> tls)
    : gateway_(gateway),
      static_dir_(std::move(static_dir)),
      server_(tls ? std::make_unique<httplib::SSLServer>(tls->cert_path.c_str(),
                                                         tls->key_path.c_str())
                  : std::make_unique<httplib::Server>()) {
    // Every open event stream holds one worker thread for as long as it lasts, so the pool has
    // room for the streams (bounded in add_event_stream) on top of the ordinary requests.
    server_->new_task_queue = [] { return new httplib::ThreadPool(kWorkerThreads); };
    // Bodies above the gateway's own limit get its JSON 413; far larger ones are cut here.
    server_->set_payload_max_length(8u << 20);
    // Every verb under /v1/ goes to the gateway (which answers 404/405 itself). Registered as
    // routes rather than a pre-routing hook so httplib has read the body first.
    auto api = [this](const httplib::Request& req, httplib::Response& res) {
        const auto in = from_httplib(req);
        if (in.query_malformed) {
            to_httplib(error_response(3, "malformed query string: a '%' must be followed by two hex "
                                         "digits",
                                      400),
                       res);
            return;
        }
        auto r = gateway_.handle(in);
        if (!r) r = error_response(5, "no route for " + req.method + " " + req.path);
        to_httplib(*r, res);
    };
    const std::string pattern = R"(/v1/.*)";
    server_->Get(pattern, api);
    server_->Post(pattern, api);
    server_->Put(pattern, api);
    server_->Patch(pattern, api);
    server_->Delete(pattern, api);
    server_->Options(pattern, api);  // 405 with Allow on a known path, as for any other verb
    server_->Get("/openapi.json", [this](const httplib::Request&, httplib::Response& res) {
        res.set_content(gateway_.openapi_json(), "application/json");
    });
    if (!static_dir_.empty()) server_->set_mount_point("/", static_dir_);
    server_->set_error_handler([](const httplib::Request& req, httplib::Response& res) {
        if (!res.body.empty()) return;
        const int code = res.status == 404 ? 5 : res.status == 413 ? 8 : 3;
        auto r = error_response(code, "HTTP " + std::to_string(res.status) + " for " + req.path,
                                res.status);
        to_httplib(r, res);
    });
}

HttpServer::~HttpServer() { stop(); }

bool HttpServer::valid() const { return server_->is_valid(); }

void HttpServer::add_get(const std::string& path, Handler handler) {
    server_->Get(
        path, [handler = std::move(handler)](const httplib::Request& req, httplib::Response& res) {
            to_httplib(handler(from_httplib(req)), res);
        });
}

void HttpServer::add_event_stream(const std::string& path, std::function<std::string()> snapshot,
                                  std::chrono::milliseconds period, std::size_t max_clients,
                                  Admit admit) {
    // More streams than spare workers would starve every other request.
    max_clients = std::min(max_clients, kMaxStreamThreads);
    auto shared_snapshot = std::make_shared<std::function<std::string()>>(std::move(snapshot));
    server_->Get(path, [this, shared_snapshot, period, max_clients, admit = std::move(admit)](
                           const httplib::Request& req, httplib::Response& res) {
        if (admit) {
            if (auto refused = admit(from_httplib(req))) {
                to_httplib(*refused, res);
                return;
            }
        }
        if (open_streams_.fetch_add(1) >= max_clients) {
            open_streams_.fetch_sub(1);
            to_httplib(error_response(8,
                                      "too many event streams open (at most " +
                                          std::to_string(max_clients) + ") for " + req.path,
                                      429),
                       res);
            return;
        }
        res.set_header("Cache-Control", "no-cache");
        res.set_header("X-Accel-Buffering", "no");
        res.set_chunked_content_provider(
            "text/event-stream",
            [this, shared_snapshot, period, first = true](std::size_t,
                                                          httplib::DataSink& sink) mutable {
                if (!first) {
                    std::unique_lock lock(stop_mu_);
                    stop_cv_.wait_for(lock, period, [this] { return stopping_.load(); });
                }
                first = false;
                if (stopping_.load()) {
                    sink.done();
                    return true;
                }
                std::string event;
                try {
                    event = "data: " + (*shared_snapshot)() + "\n\n";
                } catch (...) {
                    // A failed snapshot (database away) is reported and the stream goes on.
                    event = std::string("event: error\ndata: ") +
                            R"({"message":"snapshot failed"})" + "\n\n";
                }
                // false ends the stream: the client has gone.
                return sink.write(event.data(), event.size());
            },
            [this](bool) { open_streams_.fetch_sub(1); });
    });
}

bool HttpServer::start(const std::string& host, int port) {
    if (port == 0) {
        port_ = server_->bind_to_any_port(host);
        if (port_ <= 0) return false;
    } else {
        if (!server_->bind_to_port(host, port)) return false;
        port_ = port;
    }
    thread_ = std::thread([this] { server_->listen_after_bind(); });
    return true;
}

void HttpServer::stop() {
    if (thread_.joinable()) {
        {
            std::lock_guard lock(stop_mu_);
            stopping_ = true;
        }
        stop_cv_.notify_all();
        server_->stop();
        thread_.join();
    }
}

}  // namespace roomwise::gateway
