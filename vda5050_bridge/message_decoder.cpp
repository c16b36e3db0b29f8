#include "vda5050_bridge/message_decoder.hpp"

#include "absl/strings/str_cat.h"

namespace roomwise::vda5050 {

std::string printable(std::string_view text, std::size_t max_bytes) {
    std::string out;
    for (std::size_t i = 0; i < text.size() && i < max_bytes; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c >= 0x20 && c < 0x7f) {
            out.push_back(static_cast<char>(c));
        } else {
            absl::StrAppend(&out, "\\x", absl::Hex(c, absl::kZeroPad2));
        }
    }
    if (text.size() > max_bytes) out += "...";
    return out;
}

const char* to_string(RejectReason r) {
    switch (r) {
        case RejectReason::kTooLarge:
            return "too_large";
        case RejectReason::kNotJson:
            return "not_json";
        case RejectReason::kTooDeep:
            return "too_deep";
        case RejectReason::kSchema:
            return "schema";
        case RejectReason::kWrongVehicle:
            return "wrong_vehicle";
        case RejectReason::kUnusable:
            return "unusable";
    }
    return "?";
}

std::variant<nlohmann::json, Rejection> MessageDecoder::decode(Topic topic,
                                                               std::string_view payload) const {
    if (payload.size() > limits_.max_payload_bytes) {
        return Rejection{RejectReason::kTooLarge,
                         absl::StrCat(topic_suffix(topic), ": payload of ", payload.size(),
                                      " bytes exceeds the limit of ", limits_.max_payload_bytes)};
    }
    bool too_deep = false;
    const int max_depth = limits_.max_depth;
    // The callback sees each value's depth while parsing: a hostile 100000-deep array is cut off
    // at max_depth instead of being built (and later walked recursively by the validator).
    nlohmann::json::parser_callback_t guard =
        [&too_deep, max_depth](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
            if (depth > max_depth) too_deep = true;
            return !too_deep;
        };
    nlohmann::json doc;
    try {
        doc =
            nlohmann::json::parse(payload.begin(), payload.end(), guard, /*allow_exceptions=*/true,
                                  /*ignore_comments=*/false);
    } catch (const nlohmann::json::exception& e) {
        return Rejection{RejectReason::kNotJson,
                         absl::StrCat(topic_suffix(topic), ": not JSON: ", printable(e.what()))};
    }
    if (too_deep) {
        return Rejection{
            RejectReason::kTooDeep,
            absl::StrCat(topic_suffix(topic), ": nested deeper than ", max_depth, " levels")};
    }
    if (auto st = validator_->validate(topic, doc); !st.ok()) {
        return Rejection{RejectReason::kSchema, std::string(st.message())};
    }
    return doc;
}

}  // namespace roomwise::vda5050
