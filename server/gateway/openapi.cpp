#include "gateway/openapi.hpp"

#include <google/protobuf/descriptor.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <set>

namespace roomwise::gateway {
namespace pb = google::protobuf;
using nlohmann::json;

namespace {

std::string schema_name(const pb::Descriptor* d) { return d->full_name(); }

json scalar_schema(const pb::FieldDescriptor* f) {
    switch (f->type()) {
        case pb::FieldDescriptor::TYPE_INT32:
        case pb::FieldDescriptor::TYPE_SINT32:
        case pb::FieldDescriptor::TYPE_SFIXED32: return {{"type", "integer"}, {"format", "int32"}};
        case pb::FieldDescriptor::TYPE_UINT32:
        case pb::FieldDescriptor::TYPE_FIXED32: return {{"type", "integer"}, {"format", "uint32"}};
        // proto3 JSON writes 64-bit integers as strings.
        case pb::FieldDescriptor::TYPE_INT64:
        case pb::FieldDescriptor::TYPE_SINT64:
        case pb::FieldDescriptor::TYPE_SFIXED64:
        case pb::FieldDescriptor::TYPE_UINT64:
        case pb::FieldDescriptor::TYPE_FIXED64: return {{"type", "string"}, {"format", "int64"}};
        case pb::FieldDescriptor::TYPE_DOUBLE: return {{"type", "number"}, {"format", "double"}};
        case pb::FieldDescriptor::TYPE_FLOAT: return {{"type", "number"}, {"format", "float"}};
        case pb::FieldDescriptor::TYPE_BOOL: return {{"type", "boolean"}};
        case pb::FieldDescriptor::TYPE_STRING: return {{"type", "string"}};
        case pb::FieldDescriptor::TYPE_BYTES: return {{"type", "string"}, {"format", "byte"}};
        case pb::FieldDescriptor::TYPE_ENUM: {
            json values = json::array();
            for (int i = 0; i < f->enum_type()->value_count(); ++i) {
                values.push_back(f->enum_type()->value(i)->name());
            }
            return {{"type", "string"}, {"enum", values}};
        }
        default: return json::object();
    }
}

class SchemaBuilder {
public:
    json ref(const pb::Descriptor* d) {
        if (d->full_name() == "google.protobuf.Timestamp") {
            return {{"type", "string"}, {"format", "date-time"}};
        }
        add(d);
        return {{"$ref", "#/components/schemas/" + schema_name(d)}};
    }

    json field_schema(const pb::FieldDescriptor* f) {
        json s = f->cpp_type() == pb::FieldDescriptor::CPPTYPE_MESSAGE ? ref(f->message_type())
                                                                      : scalar_schema(f);
        if (f->is_repeated()) return {{"type", "array"}, {"items", s}};
        return s;
    }

    json schemas;

private:
    void add(const pb::Descriptor* d) {
        if (done_.contains(d->full_name())) return;
        done_.insert(d->full_name());
        json props = json::object();
        for (int i = 0; i < d->field_count(); ++i) {
            const auto* f = d->field(i);
            props[f->json_name()] = field_schema(f);
        }
        schemas[schema_name(d)] = {{"type", "object"}, {"properties", props}};
    }
    std::set<std::string> done_;
};

std::string openapi_path(const Route& r) {
    // OpenAPI writes variables as {name}; the custom verb stays literal.
    return r.path_template();
}

}  // namespace

std::string build_openapi(const std::vector<Gateway::Binding>& bindings) {
    SchemaBuilder schemas;
    json paths = json::object();
    const json error_ref = {{"$ref", "#/components/schemas/Error"}};
    for (const auto& b : bindings) {
        json op;
        op["operationId"] = b.method->service()->name() + "_" + b.method->name();
        op["tags"] = json::array({b.method->service()->name()});
        json params = json::array();
        std::set<std::string> bound(b.route.variables().begin(), b.route.variables().end());
        for (const auto& v : b.route.variables()) {
            const auto* f = b.method->input_type()->FindFieldByName(v);
            params.push_back({{"name", v},
                              {"in", "path"},
                              {"required", true},
                              {"schema", f ? schemas.field_schema(f) : json{{"type", "string"}}}});
        }
        if (b.body.empty()) {
            const auto* in = b.method->input_type();
            for (int i = 0; i < in->field_count(); ++i) {
                const auto* f = in->field(i);
                if (bound.contains(f->name()) || f->is_repeated()) continue;
                if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_MESSAGE &&
                    f->message_type()->full_name() != "google.protobuf.Timestamp") {
                    continue;
                }
                params.push_back({{"name", f->json_name()},
                                  {"in", "query"},
                                  {"required", false},
                                  {"schema", schemas.field_schema(f)}});
            }
        } else {
            const pb::Descriptor* body_type = b.method->input_type();
            if (b.body != "*") {
                if (const auto* f = body_type->FindFieldByName(b.body)) body_type = f->message_type();
            }
            op["requestBody"] = {
                {"required", true},
                {"content", {{"application/json", {{"schema", schemas.ref(body_type)}}}}}};
        }
        op["parameters"] = params;
        op["responses"] = {
            {"200",
             {{"description", "OK"},
              {"content", {{"application/json", {{"schema", schemas.ref(b.method->output_type())}}}}}}},
            {"default",
             {{"description", "An error (AIP-193)"},
              {"content", {{"application/json", {{"schema", error_ref}}}}}}}};
        std::string verb = b.route.verb();
        for (auto& c : verb) c = static_cast<char>(std::tolower(c));
        paths[openapi_path(b.route)][verb] = op;
    }
    schemas.schemas["Error"] = {
        {"type", "object"},
        {"properties",
         {{"error",
           {{"type", "object"},
            {"properties",
             {{"code", {{"type", "integer"}}},
              {"message", {{"type", "string"}}},
              {"status", {{"type", "string"}}},
              {"details", {{"type", "array"}, {"items", {{"type", "object"}}}}}}}}}}}};
    json doc = {{"openapi", "3.0.3"},
                {"info",
                 {{"title", "Roomwise API"},
                  {"version", "v1"},
                  {"description", "Fleet manager for office service robots; generated from proto/roomwise/v1."}}},
                {"paths", paths},
                {"components", {{"schemas", schemas.schemas}}}};
    return doc.dump(2);
}

}  // namespace roomwise::gateway
