// Fuzzes the REST gateway's request translation: method, path, query string and JSON body ->
// the gRPC method and its input message (Gateway::translate), then the API's request checks on
// that message. Input: "METHOD /path?query\n" followed by the body.
//
// Invariants checked (a violation aborts): every answer is either a call or an error response
// whose body is valid JSON in the AIP-193 shape with a 4xx status; a translated message
// serializes and prints as JSON.
#include <google/protobuf/util/json_util.h>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "api/request_validation.hpp"
#include "fuzz_http.hpp"
#include "roomwise/v1/environment.pb.h"
#include "roomwise/v1/tasks.pb.h"

namespace {

void check(bool ok) {
    if (!ok) std::abort();
}

void check_error(const roomwise::gateway::HttpResponse& r) {
    check(r.status >= 400 && r.status < 500);
    const auto j = nlohmann::json::parse(r.body, nullptr, /*allow_exceptions=*/false);
    check(j.is_object() && j.contains("error"));
    const auto& e = j["error"];
    check(e["code"] == r.status && e["status"].is_string() && e["message"].is_string());
}

/// The service-side checks the message would meet next.
void validate(const google::protobuf::Message& m) {
    namespace v1 = roomwise::v1;
    if (const auto* r = dynamic_cast<const v1::ListTasksRequest*>(&m)) {
        (void)roomwise::api::task_filter_from_proto(*r);
    } else if (const auto* s = dynamic_cast<const v1::SubmitTaskRequest*>(&m)) {
        (void)roomwise::api::validate(*s);
    } else if (const auto* c = dynamic_cast<const v1::SubmitChainRequest*>(&m)) {
        (void)roomwise::api::validate(*c);
    } else if (const auto* x = dynamic_cast<const v1::CancelTaskRequest*>(&m)) {
        (void)roomwise::api::validate(*x);
    } else if (const auto* u = dynamic_cast<const v1::UpdateChargingStationRequest*>(&m)) {
        (void)roomwise::api::validate(*u);
    } else if (const auto* lm = dynamic_cast<const v1::ListMeasurementsRequest*>(&m)) {
        (void)roomwise::api::validate(*lm);
    } else if (const auto* lo = dynamic_cast<const v1::ListOpenPossibilitiesRequest*>(&m)) {
        (void)roomwise::api::validate(*lo);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // No channel: translate() never calls anything.
    static const roomwise::gateway::Gateway gateway(nullptr, {});
    const auto req =
        roomwise::fuzz::request_from_bytes({reinterpret_cast<const char*>(data), size});
    const auto t = gateway.translate(req);
    if (!t) return 0;  // no route: the HTTP server's 404 or static files
    if (const auto* error = std::get_if<roomwise::gateway::HttpResponse>(&*t)) {
        check_error(*error);
        return 0;
    }
    const auto& call = std::get<roomwise::gateway::Gateway::Call>(*t);
    check(call.binding != nullptr && call.request != nullptr);
    std::string wire;
    check(call.request->SerializeToString(&wire));
    std::string json;
    check(google::protobuf::util::MessageToJsonString(*call.request, &json).ok());
    validate(*call.request);
    return 0;
}
