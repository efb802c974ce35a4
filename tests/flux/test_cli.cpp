// `granclock model` end to end: JSON on stdout, exit codes for bad input.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace {

struct Result {
    int code;
    std::string out;
};

Result run_model(const std::string& arguments) {
    const std::string command =
        std::string(GRANCLOCK_MODEL_CLI) + " model " + arguments + " 2>/dev/null";
    FILE* pipe = popen(command.c_str(), "r");
    REQUIRE(pipe != nullptr);
    std::string out;
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe))
        out.append(buffer, n);
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

const std::string kScene = GRANCLOCK_SOURCE_DIR "/scenes/model-psi19.toml";

} // namespace

TEST_CASE("model --json reports the attractor and the fixed points", "[flux][cli]") {
    const Result r = run_model(kScene + " --D 144 --json");
    REQUIRE(r.code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["attractor"]["state"] == "OSC");
    CHECK(j["attractor"]["period"].get<double>() > 0);
    CHECK(j["parameters"]["D"].get<double>() == Approx(144));
    REQUIRE(j["fixed_points"].size() == 1);
    CHECK(j["fixed_points"][0]["stability"] != "stable node");
}

TEST_CASE("model fixed-points --json lists A, B and O for ASC", "[flux][cli]") {
    const Result r = run_model("fixed-points " + kScene + " --D 192 --json");
    REQUIRE(r.code == 0);
    const auto j = nlohmann::json::parse(r.out);
    REQUIRE(j["fixed_points"].size() == 3);
    CHECK(j["fixed_points"][1]["symmetric"] == true);
    CHECK(j["fixed_points"][1]["stability"] == "saddle");
    CHECK(j["fixed_points"][0]["stable"] == true);
}

TEST_CASE("model scan --json locates the Hopf point", "[flux][cli]") {
    for (const std::string& prefix : {"scan " + kScene, kScene}) {
        const Result r = run_model(prefix + " --scan D=134:150:4 --json");
        REQUIRE(r.code == 0);
        const auto j = nlohmann::json::parse(r.out);
        CHECK(j["hopf_D"].get<double>() > 138);
        CHECK(j["hopf_D"].get<double>() < 142);
        CHECK(j["points"].size() == 5);
    }
}

TEST_CASE("model rejects bad input with exit code 2", "[flux][cli]") {
    CHECK(run_model(kScene + " --D -1").code == 2);
    CHECK(run_model(kScene + " --set collisions.particle_restitution=1.0").code == 2);
    CHECK(run_model(kScene + " --set large.count=0").code == 2);
    CHECK(run_model(kScene + " --set model.bogus=1").code == 2);
    CHECK(run_model(kScene + " --D 144 --vb 0.7").code == 2);
    CHECK(run_model("scan " + kScene + " --scan Q=1:2:3").code == 2);
    CHECK(run_model("/nonexistent.toml").code == 2);
}
