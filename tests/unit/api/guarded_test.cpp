// The API edge's one mapping of store exceptions to statuses (api::guarded over
// services::status_from_current_exception): what any store throws, named by the ports alone.
#include <gtest/gtest.h>

#include <stdexcept>

#include "api/task_service.hpp"
#include "services/ports/store_errors.hpp"

namespace roomwise::api {
namespace {

grpc::Status throwing(const std::function<void()>& f) {
    return guarded("Test", [&]() -> grpc::Status {
        f();
        return grpc::Status::OK;
    });
}

TEST(Guarded, AStoreThatCannotBeReachedIsUnavailableAndCounted) {
    const auto before = services::infrastructure_errors_total();
    const auto st = throwing([] { throw services::StoreUnavailable("database at x: refused"); });
    EXPECT_EQ(st.error_code(), grpc::StatusCode::UNAVAILABLE);
    EXPECT_EQ(st.error_message(), "database at x: refused");
    EXPECT_EQ(services::infrastructure_errors_total(), before + 1);
}

TEST(Guarded, AStoreFailureAnswersItsStatusAndCountsOnlyInfrastructure) {
    const auto before = services::infrastructure_errors_total();
    auto st = throwing(
        [] { throw services::StoreFailure(absl::InvalidArgumentError("check violated"), false); });
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_EQ(st.error_message(), "check violated");
    EXPECT_EQ(services::infrastructure_errors_total(), before);
    st = throwing([] { throw services::StoreFailure(absl::InternalError("no such table"), true); });
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INTERNAL);
    EXPECT_EQ(services::infrastructure_errors_total(), before + 1);
}

TEST(Guarded, AnyOtherExceptionIsInternalAndTheBodysStatusPassesThrough) {
    auto st = throwing([] { throw std::logic_error("bug"); });
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INTERNAL);
    EXPECT_EQ(st.error_message(), "bug");
    st = guarded("Test", [] { return grpc::Status(grpc::StatusCode::NOT_FOUND, "task 9"); });
    EXPECT_EQ(st.error_code(), grpc::StatusCode::NOT_FOUND);
}

}  // namespace
}  // namespace roomwise::api
