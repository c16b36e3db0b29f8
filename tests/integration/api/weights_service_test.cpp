#include <gmock/gmock.h>
#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include "roomwise/v1/weights.grpc.pb.h"
#include "server_env.hpp"

namespace roomwise::api::testing {
namespace {

using ::testing::HasSubstr;

class WeightsServiceTest : public ::testing::Test {
protected:
    void SetUp() override {
        stub_ = v1::WeightsService::NewStub(ServerEnvironment::get().channel());
        auto st = stub_->GetWeights(context().get(), {}, &original_);
        ASSERT_TRUE(st.ok()) << st.error_message();
    }
    void TearDown() override {
        v1::UpdateWeightsRequest req;
        *req.mutable_weights() = original_;
        v1::Weights out;
        EXPECT_TRUE(stub_->UpdateWeights(context().get(), req, &out).ok());
    }
    std::unique_ptr<v1::WeightsService::Stub> stub_;
    v1::Weights original_;
};

TEST_F(WeightsServiceTest, GetThenUpdateRoundTrips) {
    EXPECT_TRUE(original_.has_execute());
    EXPECT_TRUE(original_.has_thresholds());
    EXPECT_GT(original_.thresholds().charge_target(), original_.thresholds().charging_battery());

    v1::UpdateWeightsRequest req;
    *req.mutable_weights() = original_;
    req.mutable_weights()->mutable_execute()->set_battery(original_.execute().battery() + 0.5);
    req.mutable_weights()->mutable_door()->set_is_used(0.25);
    req.mutable_weights()->mutable_station()->set_time(1.75);
    v1::Weights updated;
    auto st = stub_->UpdateWeights(context().get(), req, &updated);
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(updated, req.weights()))
        << updated.DebugString();

    v1::Weights got;
    st = stub_->GetWeights(context().get(), {}, &got);
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(got, req.weights()))
        << got.DebugString();
}

TEST_F(WeightsServiceTest, NegativeWeightIsInvalidAndNamesTheField) {
    v1::UpdateWeightsRequest req;
    *req.mutable_weights() = original_;
    req.mutable_weights()->mutable_door()->set_time(-1.0);
    v1::Weights out;
    auto st = stub_->UpdateWeights(context().get(), req, &out);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(st.error_message(), HasSubstr("door.time"));
    EXPECT_THAT(st.error_message(), HasSubstr("-1"));

    v1::Weights got;
    ASSERT_TRUE(stub_->GetWeights(context().get(), {}, &got).ok());
    EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(got, original_));
}

TEST_F(WeightsServiceTest, MissingWeightsIsInvalid) {
    v1::Weights out;
    auto st = stub_->UpdateWeights(context().get(), {}, &out);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(st.error_message(), HasSubstr("weights"));
}

}  // namespace
}  // namespace roomwise::api::testing
