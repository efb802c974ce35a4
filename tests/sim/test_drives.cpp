// The drive table (granclock/drives.hpp): each drive has its own values and no other,
// and what the parts that describe a run ask of it.
#include "granclock/drives.hpp"

#include <catch2/catch.hpp>

#include <numbers>
#include <stdexcept>

using namespace granclock;

TEST_CASE("a drive has exactly the values of its row, at their defaults", "[drives]") {
    for (const DriveInfo* info : drive_catalog()) {
        INFO(info->name);
        const Drive drive = make_drive(info->kind);
        CHECK(drive.kind() == info->kind);
        int own = 0;
        for (const DriveParameter& p : info->parameters) {
            REQUIRE(drive.has(p.value));
            if (!info->derive) CHECK(drive.value(p.value) == p.fallback);
            ++own;
        }
        for (int v = 0; v < kDriveValueCount; ++v) {
            const auto which = static_cast<DriveValue>(v);
            bool listed = false;
            for (const DriveParameter& p : info->parameters)
                listed = listed || p.value == which;
            if (!listed) {
                CHECK_FALSE(drive.has(which));
                CHECK_THROWS_AS(drive.value(which), std::logic_error);
            }
        }
        CHECK(own == static_cast<int>(info->parameters.size()));
        CHECK(find_drive(info->name) == info);
        CHECK(&drive_info(info->kind) == info);
    }
    CHECK(find_drive("sawtooth") == nullptr);
}

TEST_CASE("a thermal floor has no V_b to read, and says so", "[drives]") {
    const Drive thermal = make_drive(DriveKind::Thermal, {{DriveValue::Temperature, 25}});
    CHECK_FALSE(thermal.speed_scale());
    CHECK_THROWS_WITH(thermal.vb(), Catch::Contains("V_b"));
    CHECK_THROWS_AS(thermal.floor_speed(), std::logic_error);
    CHECK(describe_drive(thermal, "%.3g") == "thermal, T = 25");
    CHECK(describe_drive(thermal, "%.3g", TextStyle::Markup) == "thermal, <i>T</i> = 25");
    // A value of another drive cannot be given to it.
    CHECK_THROWS_AS(make_drive(DriveKind::Thermal, {{DriveValue::Vb, 0.5}}), std::logic_error);
}

TEST_CASE("a shaken floor's speed scale is its V_b", "[drives]") {
    const Drive paper; // the paper's Fig. 2(a2)
    CHECK(paper.kind() == DriveKind::ZeroAmplitude);
    CHECK(paper.speed_scale() == 0.72);
    CHECK(paper.floor_speed() == 1.44); // v_b = 2 V_b in units of sqrt(g r1)
    CHECK(describe_drive(paper, "%.2f") == "V_b = 0.72");
    CHECK(describe_drive(paper, "%.2f", TextStyle::Markup) == "<i>V</i><sub>b</sub> = 0.72");
    const Drive saw = make_drive(DriveKind::SawTooth, {{DriveValue::Vb, 0.5}});
    CHECK(saw.amplitude() == 0.1); // the row's default
    CHECK(saw.period() == Approx(0.1));
    CHECK_FALSE(saw.has(DriveValue::Temperature));
}

TEST_CASE("the sinusoid's frequency and V_b fix each other: A omega = 2 V_b", "[drives]") {
    const double two_pi = 2 * std::numbers::pi;
    const Drive by_speed =
        make_drive(DriveKind::Sinusoidal, {{DriveValue::Vb, 0.5}, {DriveValue::Amplitude, 0.5}});
    CHECK(by_speed.frequency() == Approx(1.0 / (two_pi * 0.5)));
    const Drive by_frequency = make_drive(
        DriveKind::Sinusoidal, {{DriveValue::Frequency, 0.4}, {DriveValue::Amplitude, 0.5}});
    CHECK(by_frequency.vb() == Approx(0.5 * 0.5 * two_pi * 0.4));
}

TEST_CASE("a stroke that leaves no room below the ceiling is found by the drive's check",
          "[drives]") {
    System system;
    system.drive = make_drive(DriveKind::Sinusoidal, {{DriveValue::Amplitude, 72}});
    // 2A = 144 against a ceiling at 150 less a large diameter (4): 146 of room.
    CHECK(drive_info(DriveKind::Sinusoidal).check(system).first.empty());
    system.drive.set(DriveValue::Amplitude, 73.5);
    const auto [key, message] = drive_info(DriveKind::Sinusoidal).check(system);
    CHECK(key == "drive.amplitude");
    CHECK_THAT(message, Catch::Contains("below the ceiling"));
    // The saw-tooth's stroke is its amplitude: 73.5 fits.
    system.drive = make_drive(DriveKind::SawTooth, {{DriveValue::Amplitude, 73.5}});
    CHECK(drive_info(DriveKind::SawTooth).check(system).first.empty());
}
