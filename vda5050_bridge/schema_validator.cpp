#include "vda5050_bridge/schema_validator.hpp"

#include <array>
#include <nlohmann/json.hpp>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include "absl/strings/str_cat.h"
#include "vda5050_bridge/embedded_schemas.hpp"

namespace roomwise::vda5050 {
namespace {

constexpr std::size_t kTopics = 6;
constexpr std::size_t kMaxReportedErrors = 4;

std::size_t index_of(Topic t) { return static_cast<std::size_t>(t); }

const char* schema_text(Topic t) {
    switch (t) {
        case Topic::kOrder:
            return kSchema_order;
        case Topic::kInstantActions:
            return kSchema_instantActions;
        case Topic::kState:
            return kSchema_state;
        case Topic::kVisualization:
            return kSchema_visualization;
        case Topic::kConnection:
            return kSchema_connection;
        case Topic::kFactsheet:
            return kSchema_factsheet;
    }
    return "{}";
}

}  // namespace

struct SchemaValidator::Impl {
    std::array<valijson::Schema, kTopics> schemas;
};

SchemaValidator::SchemaValidator() : impl_(std::make_unique<Impl>()) {}
SchemaValidator::~SchemaValidator() = default;

absl::StatusOr<std::shared_ptr<const SchemaValidator>> SchemaValidator::create() {
    std::shared_ptr<SchemaValidator> v(new SchemaValidator());
    for (auto t : {Topic::kOrder, Topic::kInstantActions, Topic::kState, Topic::kVisualization,
                   Topic::kConnection, Topic::kFactsheet}) {
        // The files say draft 2020-12; they only use keywords that draft 7 has with the same
        // meaning (type, properties, required, items, enum, minimum, maximum, format, $ref to
        // definitions), which is the newest draft valijson 1.0 implements.
        try {
            const auto doc = nlohmann::json::parse(schema_text(t));
            valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
            valijson::adapters::NlohmannJsonAdapter adapter(doc);
            parser.populateSchema(adapter, v->impl_->schemas[index_of(t)]);
        } catch (const std::exception& e) {
            return absl::InternalError(
                absl::StrCat("schema ", topic_suffix(t), " does not parse: ", e.what()));
        }
    }
    return std::shared_ptr<const SchemaValidator>(std::move(v));
}

absl::Status SchemaValidator::validate(Topic topic, const nlohmann::json& message) const {
    valijson::Validator validator(valijson::Validator::kStrongTypes);
    valijson::ValidationResults results;
    valijson::adapters::NlohmannJsonAdapter adapter(message);
    if (validator.validate(impl_->schemas[index_of(topic)], adapter, &results))
        return absl::OkStatus();
    std::string text = absl::StrCat(topic_suffix(topic), " violates the VDA 5050 ", "schema:");
    valijson::ValidationResults::Error error;
    std::size_t n = 0;
    while (results.popError(error)) {
        if (n++ >= kMaxReportedErrors) continue;
        std::string where;
        for (const auto& c : error.context) where += c;
        absl::StrAppend(&text, " ", where, ": ", error.description);
    }
    if (n > kMaxReportedErrors) absl::StrAppend(&text, " (", n - kMaxReportedErrors, " more)");
    return absl::InvalidArgumentError(text);
}

}  // namespace roomwise::vda5050
