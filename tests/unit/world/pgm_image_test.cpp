#include "world/pgm_image.hpp"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace roomwise::world {
namespace {

using ::testing::HasSubstr;

TEST(PgmImage, ParsesAsciiWithComments) {
    const auto img = parse_pgm("P2\n# a comment\n3 2\n# another\n255\n0 128 255\n1 2 3\n", "a.pgm");
    ASSERT_TRUE(img.ok()) << img.status();
    EXPECT_EQ(img->width, 3);
    EXPECT_EQ(img->height, 2);
    EXPECT_EQ(img->at(1, 0), 128);
    EXPECT_EQ(img->at(2, 1), 3);
}

TEST(PgmImage, ParsesBinary) {
    std::string s = "P5\n2 2\n255\n";
    s += std::string("\x00\xff\x10\xcd", 4);
    const auto img = parse_pgm(s, "b.pgm");
    ASSERT_TRUE(img.ok()) << img.status();
    EXPECT_EQ(img->at(0, 0), 0);
    EXPECT_EQ(img->at(1, 0), 255);
    EXPECT_EQ(img->at(1, 1), 0xcd);
}

TEST(PgmImage, RejectsBadMagicNamingTheFile) {
    const auto img = parse_pgm("P6\n1 1\n255\nabc", "colour.ppm");
    ASSERT_FALSE(img.ok());
    EXPECT_THAT(std::string(img.status().message()), HasSubstr("colour.ppm"));
    EXPECT_THAT(std::string(img.status().message()), HasSubstr("P6"));
}

TEST(PgmImage, RejectsTruncatedRaster) {
    const auto img = parse_pgm("P5\n4 4\n255\nab", "t.pgm");
    ASSERT_FALSE(img.ok());
    EXPECT_THAT(std::string(img.status().message()), HasSubstr("truncated"));
    const auto ascii = parse_pgm("P2\n2 2\n255\n1 2 3\n", "t2.pgm");
    ASSERT_FALSE(ascii.ok());
    EXPECT_THAT(std::string(ascii.status().message()), HasSubstr("t2.pgm"));
}

TEST(PgmImage, RejectsPixelAboveMaxval) {
    const auto img = parse_pgm("P2\n1 1\n100\n200\n", "m.pgm");
    ASSERT_FALSE(img.ok());
    EXPECT_THAT(std::string(img.status().message()), HasSubstr("200"));
}

}  // namespace
}  // namespace roomwise::world
