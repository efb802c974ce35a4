// The "did you mean" suggestion: nearest by edit distance, none when nothing is near.
#include "granclock/nearest_word.hpp"

#include <catch2/catch.hpp>

using granclock::nearest_word;

TEST_CASE("the nearest known word is suggested for a small typo only", "[scene]") {
    const std::vector<std::string> commands{"run", "model", "render", "plot", "analyze"};
    CHECK(nearest_word("rnu", commands) == "run");      // two letters swapped
    CHECK(nearest_word("rendr", commands) == "render"); // one left out
    CHECK(nearest_word("analyse", commands) == "analyze");
    CHECK_FALSE(nearest_word("xyzzy", commands));
    CHECK_FALSE(nearest_word("r", {"render"})); // too far for its length
    const std::vector<std::string> keys{"drive.vb", "drive.kind", "output.duration"};
    CHECK(nearest_word("drive.vbb", keys) == "drive.vb");
    CHECK(nearest_word("output.durations", keys) == "output.duration");
    CHECK(nearest_word("drive.vb", keys) == "drive.vb");
}
