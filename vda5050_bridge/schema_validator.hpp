#pragma once

#include <memory>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "nlohmann/json_fwd.hpp"
#include "vda5050_bridge/topics.hpp"

namespace roomwise::vda5050 {

/// Validates a message against the official VDA 5050 2.1.0 schema of its topic (embedded, see
/// schemas/README.md). valijson stays behind the pimpl. Thread-safe after construction.
class SchemaValidator {
public:
    /// Parses the six embedded schemas; an error names the schema that did not parse.
    [[nodiscard]] static absl::StatusOr<std::shared_ptr<const SchemaValidator>> create();
    ~SchemaValidator();
    SchemaValidator(const SchemaValidator&) = delete;
    SchemaValidator& operator=(const SchemaValidator&) = delete;

    /// Ok, or InvalidArgument naming the topic and the first violations ("state:
    /// <root>[batteryState]: Missing required property 'charging'.").
    [[nodiscard]] absl::Status validate(Topic topic, const nlohmann::json& message) const;

private:
    SchemaValidator();
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace roomwise::vda5050
