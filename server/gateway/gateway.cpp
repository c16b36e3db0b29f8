#include "gateway/gateway.hpp"

#include <algorithm>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/dynamic_message.h>
#include <google/protobuf/util/json_util.h>
#include <google/protobuf/util/time_util.h>
#include <grpcpp/client_context.h>
#include <grpcpp/generic/generic_stub.h>
#include <grpcpp/support/byte_buffer.h>

#include <charconv>
#include <cmath>
#include <future>
#include <nlohmann/json.hpp>
#include <set>

#include "gateway/openapi.hpp"
#include "google/api/annotations.pb.h"

namespace roomwise::gateway {
namespace pb = google::protobuf;

namespace {

constexpr const char* kStatusNames[] = {
    "OK",        "CANCELLED",         "UNKNOWN",        "INVALID_ARGUMENT", "DEADLINE_EXCEEDED",
    "NOT_FOUND", "ALREADY_EXISTS",    "PERMISSION_DENIED", "RESOURCE_EXHAUSTED",
    "FAILED_PRECONDITION", "ABORTED", "OUT_OF_RANGE",   "UNIMPLEMENTED",    "INTERNAL",
    "UNAVAILABLE", "DATA_LOSS",       "UNAUTHENTICATED"};

constexpr int kInvalidArgument = 3;
constexpr int kNotFound = 5;

std::optional<std::pair<std::string, std::string>> verb_and_path(const google::api::HttpRule& r) {
    switch (r.pattern_case()) {
        case google::api::HttpRule::kGet: return std::make_pair("GET", r.get());
        case google::api::HttpRule::kPost: return std::make_pair("POST", r.post());
        case google::api::HttpRule::kPut: return std::make_pair("PUT", r.put());
        case google::api::HttpRule::kDelete: return std::make_pair("DELETE", r.delete_());
        case google::api::HttpRule::kPatch: return std::make_pair("PATCH", r.patch());
        default: return std::nullopt;
    }
}

const pb::FieldDescriptor* find_field(const pb::Descriptor* d, const std::string& name) {
    if (const auto* f = d->FindFieldByName(name)) return f;
    for (int i = 0; i < d->field_count(); ++i) {
        if (d->field(i)->json_name() == name) return d->field(i);
    }
    return nullptr;
}

/// Whether `s` is well-formed UTF-8 (no overlongs, no surrogates, at most U+10FFFF).
bool is_utf8(std::string_view s) {
    std::size_t i = 0;
    while (i < s.size()) {
        const auto c = static_cast<unsigned char>(s[i]);
        std::size_t n = 0;
        std::uint32_t cp = 0;
        if (c < 0x80) {
            ++i;
            continue;
        } else if (c >= 0xc2 && c <= 0xdf) {
            n = 1, cp = c & 0x1f;
        } else if (c >= 0xe0 && c <= 0xef) {
            n = 2, cp = c & 0x0f;
        } else if (c >= 0xf0 && c <= 0xf4) {
            n = 3, cp = c & 0x07;
        } else {
            return false;
        }
        if (i + n >= s.size()) return false;  // truncated sequence
        for (std::size_t k = 1; k <= n; ++k) {
            const auto cc = static_cast<unsigned char>(s[i + k]);
            if ((cc & 0xc0) != 0x80) return false;
            cp = (cp << 6) | (cc & 0x3f);
        }
        if ((n == 2 && cp < 0x800) || (n == 3 && (cp < 0x10000 || cp > 0x10ffff)) ||
            (cp >= 0xd800 && cp <= 0xdfff)) {
            return false;
        }
        i += n + 1;
    }
    return true;
}

/// Sets a scalar field (or a Timestamp) from its text form; returns an error message on failure.
std::optional<std::string> set_from_text(pb::Message* msg, const pb::FieldDescriptor* f,
                                         const std::string& text) {
    const auto* refl = msg->GetReflection();
    auto wrong = [&](const char* what) {
        return "invalid value '" + text + "' for field '" + f->name() + "': expected " + what;
    };
    if (f->is_repeated()) return "field '" + f->name() + "' cannot be set from a query parameter";
    auto parse_int = [&](auto& out) {
        const char* end = text.data() + text.size();
        auto [p, ec] = std::from_chars(text.data(), end, out);
        return ec == std::errc() && p == end;
    };
    switch (f->cpp_type()) {
        case pb::FieldDescriptor::CPPTYPE_INT32: {
            int32_t v;
            if (!parse_int(v)) return wrong("a 32-bit integer");
            refl->SetInt32(msg, f, v);
            return std::nullopt;
        }
        case pb::FieldDescriptor::CPPTYPE_INT64: {
            int64_t v;
            if (!parse_int(v)) return wrong("a 64-bit integer");
            refl->SetInt64(msg, f, v);
            return std::nullopt;
        }
        case pb::FieldDescriptor::CPPTYPE_UINT32: {
            uint32_t v;
            if (!parse_int(v)) return wrong("an unsigned integer");
            refl->SetUInt32(msg, f, v);
            return std::nullopt;
        }
        case pb::FieldDescriptor::CPPTYPE_UINT64: {
            uint64_t v;
            if (!parse_int(v)) return wrong("an unsigned integer");
            refl->SetUInt64(msg, f, v);
            return std::nullopt;
        }
        case pb::FieldDescriptor::CPPTYPE_DOUBLE:
        case pb::FieldDescriptor::CPPTYPE_FLOAT: {
            char* end = nullptr;
            double v = std::strtod(text.c_str(), &end);
            if (text.empty() || end != text.c_str() + text.size()) return wrong("a number");
            if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_DOUBLE) {
                refl->SetDouble(msg, f, v);
            } else {
                refl->SetFloat(msg, f, static_cast<float>(v));
            }
            return std::nullopt;
        }
        case pb::FieldDescriptor::CPPTYPE_BOOL:
            if (text == "true" || text == "1") {
                refl->SetBool(msg, f, true);
            } else if (text == "false" || text == "0") {
                refl->SetBool(msg, f, false);
            } else {
                return wrong("true or false");
            }
            return std::nullopt;
        case pb::FieldDescriptor::CPPTYPE_STRING:
            // proto3 strings are UTF-8; the gRPC server would refuse the whole message.
            if (f->type() == pb::FieldDescriptor::TYPE_STRING && !is_utf8(text)) {
                return "invalid value for field '" + f->name() + "': not valid UTF-8";
            }
            refl->SetString(msg, f, text);
            return std::nullopt;
        case pb::FieldDescriptor::CPPTYPE_ENUM: {
            const auto* e = f->enum_type()->FindValueByName(text);
            if (e == nullptr) {
                int32_t n;
                if (parse_int(n)) e = f->enum_type()->FindValueByNumber(n);
            }
            if (e == nullptr) return wrong(("a value of " + f->enum_type()->name()).c_str());
            refl->SetEnum(msg, f, e);
            return std::nullopt;
        }
        case pb::FieldDescriptor::CPPTYPE_MESSAGE:
            if (f->message_type()->full_name() == "google.protobuf.Timestamp") {
                pb::Timestamp ts;
                if (!pb::util::TimeUtil::FromString(text, &ts)) {
                    return wrong("an RFC 3339 timestamp");
                }
                refl->MutableMessage(msg, f)->CopyFrom(ts);
                return std::nullopt;
            }
            return "field '" + f->name() + "' cannot be set from a query parameter";
    }
    return wrong("a scalar");
}

/// Finds a key given twice in one JSON object. proto3 JSON silently keeps the last, other
/// parsers the first: a request must mean one thing, so the gateway refuses such bodies.
class DuplicateKeyFinder final : public nlohmann::json_sax<nlohmann::json> {
public:
    std::optional<std::string> duplicate;

    bool null() override { return true; }
    bool boolean(bool) override { return true; }
    bool number_integer(number_integer_t) override { return true; }
    bool number_unsigned(number_unsigned_t) override { return true; }
    bool number_float(number_float_t, const string_t&) override { return true; }
    bool string(string_t&) override { return true; }
    bool binary(binary_t&) override { return true; }
    bool start_object(std::size_t) override {
        keys_.emplace_back();
        return true;
    }
    bool key(string_t& k) override {
        if (!keys_.back().insert(k).second) {
            duplicate = k;
            return false;  // stop: one is enough
        }
        return true;
    }
    bool end_object() override {
        keys_.pop_back();
        return true;
    }
    bool start_array(std::size_t) override { return true; }
    bool end_array() override { return true; }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
        return false;  // malformed JSON: protobuf's parser reports it
    }

private:
    std::vector<std::set<std::string>> keys_;  ///< keys seen per open object, innermost last
};

std::optional<std::string> duplicate_key(const std::string& body) {
    DuplicateKeyFinder finder;
    (void)nlohmann::json::sax_parse(body, &finder, nlohmann::json::input_format_t::json,
                                    /*strict=*/true);
    return finder.duplicate;
}

std::string json_error_text(const pb::util::Status& s) {
    std::string m(s.message());
    return m.empty() ? "malformed JSON" : m;
}

}  // namespace

const char* status_name(int code) {
    if (code < 0 || code > 16) return "UNKNOWN";
    return kStatusNames[code];
}

int http_status_for(int code) {
    switch (code) {
        case 0: return 200;
        case 1: return 499;
        case 2: return 500;
        case 3: return 400;
        case 4: return 504;
        case 5: return 404;
        case 6: return 409;
        case 7: return 403;
        case 8: return 429;
        case 9: return 400;
        case 10: return 409;
        case 11: return 400;
        case 12: return 501;
        case 13: return 500;
        case 14: return 503;
        case 15: return 500;
        case 16: return 401;
        default: return 500;
    }
}

HttpResponse error_response(int grpc_code, const std::string& message, int http_status) {
    if (http_status == 0) http_status = http_status_for(grpc_code);
    nlohmann::json j;
    j["error"] = {{"code", http_status},
                  {"message", message},
                  {"status", status_name(grpc_code)},
                  {"details", nlohmann::json::array()}};
    HttpResponse r;
    r.status = http_status;
    // Messages echo the client's input, which need not be UTF-8: replace, never throw.
    r.body = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    return r;
}

namespace {

/// The route's input message from path variables, query parameters and body.
std::variant<Gateway::Call, HttpResponse> build_call(
    const Gateway::Binding& b, const HttpRequest& req,
    const std::map<std::string, std::string>& vars) {
    const auto* input = b.method->input_type();
    std::unique_ptr<pb::Message> msg(
        pb::MessageFactory::generated_factory()->GetPrototype(input)->New());

    pb::util::JsonParseOptions parse;
    parse.ignore_unknown_fields = false;
    if (!b.body.empty()) {
        const std::string body = req.body.empty() ? "{}" : req.body;
        if (auto dup = duplicate_key(body)) {
            return error_response(kInvalidArgument,
                                  "invalid JSON body: key '" + *dup + "' appears twice in one object");
        }
        if (b.body == "*") {
            auto st = pb::util::JsonStringToMessage(body, msg.get(), parse);
            if (!st.ok()) return error_response(kInvalidArgument, "invalid JSON body: " + json_error_text(st));
        } else {
            const auto* f = input->FindFieldByName(b.body);
            if (f == nullptr || f->cpp_type() != pb::FieldDescriptor::CPPTYPE_MESSAGE) {
                return error_response(13, "bad body binding " + b.body);
            }
            auto* sub = msg->GetReflection()->MutableMessage(msg.get(), f);
            auto st = pb::util::JsonStringToMessage(body, sub, parse);
            if (!st.ok()) return error_response(kInvalidArgument, "invalid JSON body: " + json_error_text(st));
        }
    } else if (!req.body.empty() && req.body.find_first_not_of(" \t\r\n") != std::string::npos) {
        return error_response(kInvalidArgument, req.method + " " + b.route.path_template() +
                                                    " takes no request body");
    }
    for (const auto& [k, v] : req.query) {
        const auto* f = find_field(input, k);
        // Query parameters may only name fields not bound by the path or the body.
        if (f == nullptr || b.body == "*" || vars.contains(f->name())) {
            return error_response(kInvalidArgument, "unknown query parameter '" + k + "'");
        }
        if (auto err = set_from_text(msg.get(), f, v)) return error_response(kInvalidArgument, *err);
    }
    for (const auto& [k, v] : vars) {
        const auto* f = input->FindFieldByName(k);
        if (f == nullptr) return error_response(13, "route variable " + k + " has no field");
        if (auto err = set_from_text(msg.get(), f, v)) {
            return error_response(f->cpp_type() == pb::FieldDescriptor::CPPTYPE_STRING ? kInvalidArgument
                                                                                  : kNotFound,
                                  *err);
        }
    }

    return Gateway::Call{&b, std::move(msg)};
}

}  // namespace

HttpResponse call_error_response(int grpc_code, const std::string& message,
                                 const std::string& retry_after) {
    auto r = error_response(grpc_code, message);
    if (grpc_code == grpc::StatusCode::UNAUTHENTICATED) {
        r.headers["WWW-Authenticate"] = R"(Bearer realm="roomwise")";
    } else if (grpc_code == grpc::StatusCode::RESOURCE_EXHAUSTED) {
        const bool digits = !retry_after.empty() && retry_after.size() < 8 &&
                            retry_after.find_first_not_of("0123456789") == std::string::npos;
        r.headers["Retry-After"] = digits ? retry_after : "1";
    }
    return r;
}

Gateway::Gateway(std::shared_ptr<grpc::Channel> channel, Options options)
    : channel_(std::move(channel)), options_(std::move(options)) {
    const auto* pool = pb::DescriptorPool::generated_pool();
    for (const auto& name : options_.services) {
        const auto* service = pool->FindServiceByName(name);
        if (service == nullptr) continue;
        for (int i = 0; i < service->method_count(); ++i) {
            const auto* m = service->method(i);
            if (!m->options().HasExtension(google::api::http)) continue;
            const auto& rule = m->options().GetExtension(google::api::http);
            auto vp = verb_and_path(rule);
            if (!vp) continue;
            auto route = Route::parse(vp->first, vp->second);
            if (!route) continue;
            bindings_.push_back({*route, m, rule.body()});
        }
    }
    openapi_ = build_openapi(bindings_);
}

std::optional<HttpResponse> Gateway::handle(const HttpRequest& req) const {
    auto t = translate(req);
    if (!t) return std::nullopt;
    if (auto* error = std::get_if<HttpResponse>(&*t)) return std::move(*error);
    return invoke(std::get<Call>(*t), req);
}

std::optional<std::variant<Gateway::Call, HttpResponse>> Gateway::translate(
    const HttpRequest& req) const {
    bool path_known = false;
    std::vector<std::string> allowed;
    for (const auto& b : bindings_) {
        auto vars = b.route.match(req.path);
        if (!vars) continue;
        path_known = true;
        allowed.push_back(b.route.verb());
        if (b.route.verb() != req.method) continue;
        if (req.body.size() > options_.max_body_bytes) {
            return error_response(8, "request body of " + std::to_string(req.body.size()) +
                                         " bytes exceeds the limit of " +
                                         std::to_string(options_.max_body_bytes),
                                  413);
        }
        return build_call(b, req, *vars);
    }
    if (!path_known) return std::nullopt;
    auto r = error_response(12, "method " + req.method + " is not allowed on " + req.path, 405);
    std::sort(allowed.begin(), allowed.end());
    allowed.erase(std::unique(allowed.begin(), allowed.end()), allowed.end());
    std::string allow;
    for (const auto& a : allowed) allow += (allow.empty() ? "" : ", ") + a;
    r.headers["Allow"] = allow;
    return r;
}

HttpResponse Gateway::invoke(const Call& call, const HttpRequest& req) const {
    const Binding& b = *call.binding;
    std::string wire;
    call.request->SerializeToString(&wire);
    grpc::Slice slice(wire);
    grpc::ByteBuffer request_buf(&slice, 1);
    grpc::ByteBuffer response_buf;
    grpc::ClientContext ctx;
    ctx.set_deadline(std::chrono::system_clock::now() + options_.deadline);
    // The caller's credentials go on as gRPC metadata: one check on the gRPC side serves REST
    // and gRPC alike.
    if (auto it = req.headers.find("authorization"); it != req.headers.end()) {
        ctx.AddMetadata("authorization", it->second);
    }
    if (!options_.forward_secret.empty()) {
        ctx.AddMetadata("x-roomwise-gateway", options_.forward_secret);
        ctx.AddMetadata("x-roomwise-client-address", req.remote_address);
    }
    grpc::GenericStub stub(channel_);
    std::promise<grpc::Status> done;
    const std::string method_path =
        "/" + b.method->service()->full_name() + "/" + b.method->name();
    stub.UnaryCall(&ctx, method_path, grpc::StubOptions(), &request_buf, &response_buf,
                   [&done](grpc::Status s) { done.set_value(std::move(s)); });
    grpc::Status status = done.get_future().get();
    if (!status.ok()) {
        std::string retry_after;
        const auto& trailers = ctx.GetServerTrailingMetadata();
        if (auto it = trailers.find("retry-after"); it != trailers.end()) {
            retry_after.assign(it->second.data(), it->second.size());
        }
        return call_error_response(status.error_code(), status.error_message(), retry_after);
    }
    std::vector<grpc::Slice> slices;
    response_buf.Dump(&slices);
    std::string out_wire;
    for (const auto& s : slices) out_wire.append(reinterpret_cast<const char*>(s.begin()), s.size());
    std::unique_ptr<pb::Message> out(
        pb::MessageFactory::generated_factory()->GetPrototype(b.method->output_type())->New());
    if (!out->ParseFromString(out_wire)) return error_response(13, "malformed response");
    pb::util::JsonPrintOptions print;
    print.always_print_primitive_fields = true;
    HttpResponse r;
    auto st = pb::util::MessageToJsonString(*out, &r.body, print);
    if (!st.ok()) return error_response(13, "cannot encode response");
    return r;
}

}  // namespace roomwise::gateway
