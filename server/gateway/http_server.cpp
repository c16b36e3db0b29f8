#include "gateway/http_server.hpp"

#include <httplib.h>

#include <cctype>

namespace roomwise::gateway {
namespace {

HttpRequest from_httplib(const httplib::Request& r) {
    HttpRequest out;
    out.method = r.method;
    out.path = r.path;
    // Query parameters come from the URL only: httplib also folds a form-encoded body into
    // `params`, and a JSON body sent with curl's default content type must not become one.
    if (auto q = r.target.find('?'); q != std::string::npos) {
        httplib::Params params;
        httplib::detail::parse_query_text(r.target.substr(q + 1), params);
        for (const auto& [k, v] : params) out.query.emplace(k, v);
    }
    out.body = r.body;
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

HttpServer::HttpServer(const Gateway& gateway, std::string static_dir)
    : gateway_(gateway), static_dir_(std::move(static_dir)),
      server_(std::make_unique<httplib::Server>()) {
    // Bodies above the gateway's own limit get its JSON 413; far larger ones are cut here.
    server_->set_payload_max_length(8u << 20);
    // Every verb under /v1/ goes to the gateway (which answers 404/405 itself). Registered as
    // routes rather than a pre-routing hook so httplib has read the body first.
    auto api = [this](const httplib::Request& req, httplib::Response& res) {
        auto r = gateway_.handle(from_httplib(req));
        if (!r) r = error_response(5, "no route for " + req.method + " " + req.path);
        to_httplib(*r, res);
    };
    const std::string pattern = R"(/v1/.*)";
    server_->Get(pattern, api);
    server_->Post(pattern, api);
    server_->Put(pattern, api);
    server_->Patch(pattern, api);
    server_->Delete(pattern, api);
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

void HttpServer::add_get(const std::string& path, Handler handler) {
    server_->Get(path, [handler = std::move(handler)](const httplib::Request& req,
                                                       httplib::Response& res) {
        to_httplib(handler(from_httplib(req)), res);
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
        server_->stop();
        thread_.join();
    }
}

}  // namespace roomwise::gateway
