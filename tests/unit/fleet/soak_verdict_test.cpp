#include "fleet/soak_verdict.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace roomwise::bench {
namespace {

// A sample a minute for ten minutes; rss and pending as given per minute.
std::vector<SoakSample> minutes(const std::vector<double>& rss,
                                const std::vector<double>& pending) {
    std::vector<SoakSample> out;
    for (std::size_t i = 0; i < rss.size(); ++i) {
        out.push_back({60.0 * static_cast<double>(i), rss[i], pending[i]});
    }
    return out;
}

TEST(SoakVerdict, FlatMemoryAndFlatBacklogPass) {
    const auto s = minutes({65, 70, 72, 73, 73.5, 74, 74.5, 75, 75.2, 75.5, 75.8},
                           {60, 42, 49, 67, 64, 70, 66, 58, 72, 61, 69});
    const auto v = soak_verdict(s);
    EXPECT_EQ(v.outcome, SoakOutcome::kPass);
    EXPECT_DOUBLE_EQ(v.from.t_s, 300.0);  // the window is the last five minutes
    EXPECT_DOUBLE_EQ(v.to.t_s, 600.0);
    EXPECT_NEAR(v.growth_mib(), 1.8, 1e-9);
}

TEST(SoakVerdict, MemoryGrowingWithAFlatBacklogFails) {
    const auto s = minutes({65, 70, 72, 74, 76, 78, 80, 82, 84, 86, 88},
                           {60, 42, 49, 67, 64, 70, 66, 58, 72, 61, 69});
    EXPECT_EQ(soak_verdict(s).outcome, SoakOutcome::kFail);
}

// The run of 2fbbcef (docs/benchmarks.md): pending 93 -> 527 over the last five minutes.
TEST(SoakVerdict, AGrowingBacklogIsNoMemoryVerdict) {
    const auto s = minutes({65.3, 74.1, 75.7, 79.3, 80.7, 83.6, 94.3, 96.9, 102.3, 105.3, 112.4},
                           {85, 42, 49, 67, 64, 93, 155, 234, 335, 430, 527});
    const auto v = soak_verdict(s);
    EXPECT_EQ(v.outcome, SoakOutcome::kBacklog);
    EXPECT_DOUBLE_EQ(v.backlog_growth(), 434.0);
    const auto line = soak_line(v);
    EXPECT_NE(line.find("pending tasks 93 -> 527"), std::string::npos) << line;
    EXPECT_NE(line.find("BACKLOG"), std::string::npos) << line;
    EXPECT_NE(line.find("fell behind its workload"), std::string::npos) << line;
}

TEST(SoakVerdict, TheBacklogAllowanceScalesWithTheQueue) {
    SoakLimits limits;
    // +60 on a queue of 200 is within half of it; +60 on a queue of 20 is not within 50.
    const auto big = minutes({70, 70, 70, 70, 70, 70}, {200, 200, 210, 230, 250, 260});
    const auto small = minutes({70, 70, 70, 70, 70, 70}, {20, 20, 30, 50, 70, 80});
    EXPECT_EQ(soak_verdict(big, limits).outcome, SoakOutcome::kPass);
    EXPECT_EQ(soak_verdict(small, limits).outcome, SoakOutcome::kBacklog);
}

TEST(SoakVerdict, AShortRunUsesItsFirstSampleAndSaysSo) {
    const auto s = minutes({70, 71, 71.5}, {50, 52, 51});
    const auto v = soak_verdict(s);
    EXPECT_DOUBLE_EQ(v.from.t_s, 0.0);
    EXPECT_EQ(v.outcome, SoakOutcome::kPass);
    EXPECT_NE(soak_line(v).find("shorter than the window"), std::string::npos);
}

}  // namespace
}  // namespace roomwise::bench
