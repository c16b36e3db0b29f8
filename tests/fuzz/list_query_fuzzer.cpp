// Fuzzes the list filters: a query string for GET /v1/tasks (or /v1/measurements when the first
// byte is odd) -> the gateway's query-parameter parsing -> the ListTasks filter checks
// (task_filter_from_proto) -> the AIP-158 page token decoder. The raw input is also decoded as a
// token directly, and as a token's payload (base64-encoded first).
//
// Invariants: a token that decodes re-encodes to a token that decodes to the same key.
#include <cstdlib>

#include "absl/strings/escaping.h"
#include "api/request_validation.hpp"
#include "fuzz_http.hpp"
#include "roomwise/v1/environment.pb.h"
#include "roomwise/v1/tasks.pb.h"
#include "services/ports/page_token.hpp"

namespace {

void check(bool ok) {
    if (!ok) std::abort();
}

void token_round_trip(std::string_view token) {
    namespace services = roomwise::services;
    if (auto key = services::decode_task_page_token(token)) {
        auto again = services::decode_task_page_token(services::encode_task_page_token(*key));
        check(again && again->created_at == key->created_at && again->id == key->id);
    }
    if (auto id = services::decode_measurement_page_token(token)) {
        auto again =
            services::decode_measurement_page_token(services::encode_measurement_page_token(*id));
        check(again && *again == *id);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const roomwise::gateway::Gateway gateway(nullptr, {});
    const std::string_view in(reinterpret_cast<const char*>(data), size);
    token_round_trip(in);
    // The same bytes as a token's payload, so mutations reach the decoder's parsing directly
    // instead of having to find valid base64 first.
    token_round_trip(absl::WebSafeBase64Escape(absl::string_view(in.data(), in.size())));
    if (in.empty()) return 0;

    roomwise::gateway::HttpRequest req;
    req.method = "GET";
    const bool measurements = (static_cast<unsigned char>(in[0]) & 1) != 0;
    req.path = measurements ? "/v1/measurements" : "/v1/tasks";
    roomwise::fuzz::parse_query(in.substr(1), req);
    const auto t = gateway.translate(req);
    check(t.has_value());  // both paths are routes
    const auto* call = std::get_if<roomwise::gateway::Gateway::Call>(&*t);
    if (call == nullptr) return 0;  // a 400 for a parameter
    if (measurements) {
        const auto& r = dynamic_cast<const roomwise::v1::ListMeasurementsRequest&>(*call->request);
        if (roomwise::api::validate(r).ok()) token_round_trip(r.page_token());
        return 0;
    }
    const auto& r = dynamic_cast<const roomwise::v1::ListTasksRequest&>(*call->request);
    const auto filter = roomwise::api::task_filter_from_proto(r);
    if (filter.ok()) token_round_trip(r.page_token());
    return 0;
}
