// Property: for every model, observing measurements one by one in time order gives the same
// predictions as rebuild() from the same measurements in any order.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "prediction/predictor_factory.hpp"
#include "synthetic_traces.hpp"

namespace roomwise::prediction {
namespace {

using namespace testing;

std::vector<domain::Measurement> random_sequence(std::mt19937_64& rng, int n, int doors = 4) {
    std::vector<domain::Measurement> out;
    std::uniform_int_distribution<int> door(1, doors);
    std::uniform_int_distribution<long> gap_s(1, 4 * 3600);
    std::bernoulli_distribution coin(0.2);
    std::map<domain::DoorId, bool> last_state;
    auto t = at(0, 6);
    for (int i = 0; i < n; ++i) {
        t += seconds(gap_s(rng));
        domain::Measurement m;
        m.id = i + 1;
        m.door_id = door(rng);
        m.measured_at = t;
        // Persistent-ish: a door repeats its previous state most of the time.
        auto& prev = last_state[m.door_id];
        if (coin(rng)) prev = !prev;
        m.open = prev;
        out.push_back(m);
    }
    return out;
}

class RebuildEqualsIncremental : public ::testing::TestWithParam<std::string> {};

TEST_P(RebuildEqualsIncremental, OnRandomSequences) {
    PredictorConfig config;
    config.pooled.door_group = {{1, "office"}, {2, "office"}, {3, "kitchen"}};
    config.periodic.min_scored = 5;
    config.persistence.min_pairs = 3;
    config.automatic.min_scored = 5;
    config.pooled.half_life = hours(24);  // short, so that forgetting is exercised
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        std::mt19937_64 rng(seed);
        const auto seq = random_sequence(rng, 400);
        auto incremental = make_predictor(GetParam(), config);
        auto rebuilt = make_predictor(GetParam(), config);
        ASSERT_TRUE(incremental.ok()) << incremental.status();
        ASSERT_TRUE(rebuilt.ok());
        for (const auto& m : seq) (*incremental)->observe(m.door_id, m.measured_at, m.open);
        auto shuffled = seq;
        std::shuffle(shuffled.begin(), shuffled.end(), rng);
        // Something stale first: rebuild must forget it.
        (*rebuilt)->observe(9, at(0, 1), true);
        (*rebuilt)->rebuild(shuffled);

        const auto last = seq.back().measured_at;
        std::uniform_int_distribution<long> ahead_s(0, 14 * 86400);
        for (int q = 0; q < 200; ++q) {
            const domain::DoorId door = 1 + q % 5;  // door 5 was never seen
            const auto t = last + seconds(ahead_s(rng)) - hours(24);
            EXPECT_NEAR((*incremental)->p_open(door, t), (*rebuilt)->p_open(door, t), 1e-9)
                << GetParam() << " seed " << seed << " door " << door;
            EXPECT_NEAR((*incremental)->uncertainty(door, t), (*rebuilt)->uncertainty(door, t),
                        1e-9);
        }
        EXPECT_EQ((*incremental)->describe(1), (*rebuilt)->describe(1));
    }
}

TEST_P(RebuildEqualsIncremental, InALargeGroup) {
    // More doors in one group than re-estimate their pooling on every measurement.
    PredictorConfig config;
    for (int d = 1; d <= 40; ++d) config.pooled.door_group[d] = "office";
    std::mt19937_64 rng(99);
    const auto seq = random_sequence(rng, 1500, 40);
    auto incremental = make_predictor(GetParam(), config);
    auto rebuilt = make_predictor(GetParam(), config);
    ASSERT_TRUE(incremental.ok() && rebuilt.ok());
    for (const auto& m : seq) (*incremental)->observe(m.door_id, m.measured_at, m.open);
    auto shuffled = seq;
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    (*rebuilt)->rebuild(shuffled);
    for (int q = 0; q < 200; ++q) {
        const domain::DoorId door = 1 + q % 41;
        const auto t = seq.back().measured_at + minutes(17 * q);
        EXPECT_NEAR((*incremental)->p_open(door, t), (*rebuilt)->p_open(door, t), 1e-9)
            << GetParam() << " door " << door;
    }
}

INSTANTIATE_TEST_SUITE_P(AllModels, RebuildEqualsIncremental,
                         ::testing::ValuesIn(predictor_names()),
                         [](const auto& info) { return info.param; });

TEST(Predictor, RebuildSortsByTimeThenId) {
    auto model = make_predictor("persistence", {});
    ASSERT_TRUE(model.ok());
    domain::Measurement a{.id = 2, .door_id = 1, .measured_at = at(0, 10), .open = true};
    domain::Measurement b{.id = 1, .door_id = 1, .measured_at = at(0, 10), .open = false};
    std::vector<domain::Measurement> ms{a, b};
    (*model)->rebuild(ms);
    // id 1 (closed) then id 2 (open): the latest is open.
    EXPECT_GT((*model)->p_open(1, at(0, 10, 1)), 0.5);
}

}  // namespace
}  // namespace roomwise::prediction
