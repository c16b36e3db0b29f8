#pragma once

#include <grpcpp/channel.h>

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "gateway/route.hpp"

namespace google::protobuf {
class Message;
class MethodDescriptor;
}  // namespace google::protobuf

namespace roomwise::gateway {

/// An HTTP request as the gateway sees it (independent of the HTTP library).
struct HttpRequest {
    std::string method;
    std::string path;
    std::multimap<std::string, std::string> query;
    bool query_malformed = false;  ///< the URL's query had a bad percent-escape (400)
    std::string body;
    std::map<std::string, std::string> headers;  ///< lower-case names
    std::string remote_address;                  ///< the client's IP address
};

struct HttpResponse {
    int status = 200;
    std::string content_type = "application/json";
    std::string body;
    std::map<std::string, std::string> headers;
};

/// The REST face of the gRPC API. Routes come from the google.api.http annotations of the
/// compiled descriptors; JSON <-> protobuf by protobuf's proto3 JSON mapping; every call goes
/// through `channel` (an in-process channel to the same gRPC server), so validation, auth and
/// errors are those of the gRPC services.
class Gateway {
public:
    struct Options {
        std::size_t max_body_bytes = 1 << 20;
        std::chrono::milliseconds deadline{10'000};
        /// Fully-qualified services to expose.
        std::vector<std::string> services = {"roomwise.v1.TaskService",
                                             "roomwise.v1.EnvironmentService",
                                             "roomwise.v1.WeightsService"};
        /// Sent as `x-roomwise-gateway` with the client's address (`x-roomwise-client-address`),
        /// so the server's rate limit counts HTTP clients apart; the server trusts the address
        /// only with this secret. Empty: neither is sent.
        std::string forward_secret;
    };

    Gateway(std::shared_ptr<grpc::Channel> channel, Options options);

    /// Handles a request under the API's routes; nullopt when no route's path matches (the
    /// caller may then serve static files or 404).
    [[nodiscard]] std::optional<HttpResponse> handle(const HttpRequest& request) const;

    /// The OpenAPI 3 document describing every route.
    [[nodiscard]] const std::string& openapi_json() const { return openapi_; }

    struct Binding {
        Route route;
        const google::protobuf::MethodDescriptor* method = nullptr;
        std::string body;  ///< "" (no body), "*" or a field name
    };
    [[nodiscard]] const std::vector<Binding>& bindings() const { return bindings_; }

    /// A request mapped to its gRPC call: the route's binding and the method's input message.
    struct Call {
        const Binding* binding = nullptr;
        std::unique_ptr<google::protobuf::Message> request;
    };
    /// Maps a request to its gRPC method and input message (path variables, query parameters,
    /// proto3 JSON body) without calling anything: what `handle` sends. The error response
    /// (400, 404, 405, 413) when the request does not map; nullopt when no route's path matches.
    /// Needs no channel, so tests and fuzzers may construct the gateway with a null one.
    [[nodiscard]] std::optional<std::variant<Call, HttpResponse>> translate(
        const HttpRequest& request) const;

private:
    HttpResponse invoke(const Call& call, const HttpRequest& req) const;

    std::shared_ptr<grpc::Channel> channel_;
    Options options_;
    std::vector<Binding> bindings_;
    std::string openapi_;
};

/// The error response of a failed call: error_response plus `WWW-Authenticate: Bearer` for
/// UNAUTHENTICATED (401) and `Retry-After` (seconds, from the `retry-after` trailing metadata,
/// else 1) for RESOURCE_EXHAUSTED (429).
[[nodiscard]] HttpResponse call_error_response(int grpc_code, const std::string& message,
                                               const std::string& retry_after = "");

/// AIP-193 error body for a gRPC status code (numbering of google/rpc/code.proto). The HTTP
/// status is the code's mapping unless `http_status` overrides it (405, 413).
[[nodiscard]] HttpResponse error_response(int grpc_code, const std::string& message,
                                          int http_status = 0);

/// HTTP status for a gRPC status code, per google/rpc/code.proto.
[[nodiscard]] int http_status_for(int grpc_code);

/// The canonical name of a gRPC status code, e.g. "INVALID_ARGUMENT".
[[nodiscard]] const char* status_name(int grpc_code);

}  // namespace roomwise::gateway
