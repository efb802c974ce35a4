#include "numerics.hpp"
#include "bench_timing.hpp"

#include "convergence.hpp"

#include "granclock/drives.hpp"
#include "granclock/errors.hpp"
#include "granclock/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace granclock::accuracy {
namespace {

using granclock::bench::seconds_since;

double relative_drift(const Simulator& sim, double e0) {
    return std::abs(sim.energy().total() - e0) / std::abs(e0);
}

std::string number(const char* format, double value) {
    char text[64];
    std::snprintf(text, sizeof text, format, value);
    return text;
}

} // namespace

Scene elastic_fixed_floor(Scene scene) {
    scene.system.restitution.particle = scene.system.restitution.wall = 1;
    scene.system.drive = make_drive(DriveKind::ZeroAmplitude, {{DriveValue::Vb, 0}});
    return scene;
}

std::string energy_drift(const Scene& scene, double max_events, std::vector<DriftPoint>& points) {
    const Scene elastic = elastic_fixed_floor(scene);
    Simulator sim(elastic.system, elastic.engine, elastic.initial);
    const double e0 = sim.energy().total();
    std::string table = "| events | simulated time | wall s | \\|E - E0\\| / E0 | per event | "
                        "per time unit |\n|---|---|---|---|---|---|\n";
    const auto start = std::chrono::steady_clock::now();
    for (double events = 1e3; events <= max_events * 1.0001; events *= 10) {
        sim.advance_events(static_cast<std::uint64_t>(events) - sim.stats().total());
        const DriftPoint p{events, seconds_since(start), sim.time(), relative_drift(sim, e0)};
        points.push_back(p);
        table += "| " + number("%.0e", p.events) + " | " + number("%.4g", p.time) + " | " +
                 number("%.2f", p.wall) + " | " + number("%.2e", p.drift) + " | " +
                 number("%.1e", p.drift / p.events) + " | " + number("%.1e", p.drift / p.time) +
                 " |\n";
    }
    return table;
}

std::string rebase_effect(const Scene& scene, double events) {
    std::string table = "| engine.rebase_interval | rebases | events/s | \\|E - E0\\| / E0 after " +
                        number("%.0e", events) + " events |\n|---|---|---|---|\n";
    for (const double interval : {0.5, 5.0, 50.0, 500.0, 5000.0}) {
        Scene elastic = elastic_fixed_floor(scene);
        elastic.engine.rebase_interval = interval;
        Simulator sim(elastic.system, elastic.engine, elastic.initial);
        const double e0 = sim.energy().total();
        const auto start = std::chrono::steady_clock::now();
        sim.advance_events(static_cast<std::uint64_t>(events));
        const double wall = seconds_since(start);
        table += "| " + number("%g", interval) + " | " +
                 number("%.0f", std::floor(sim.time() / interval)) + " | " +
                 number("%.3g", events / wall) + " | " + number("%.2e", relative_drift(sim, e0)) +
                 " |\n";
    }
    return table;
}

namespace {

std::string estimate_text(double value, double error, const char* format) {
    return number(format, value) + " ± " + number(format, error);
}

std::string mean_text(const SpeciesSummary& s) {
    if (s.batches < 2) return number("%.3f", s.mean) + " (under 2 batches: no error)";
    return estimate_text(s.mean, s.mean_error, "%.3f");
}

} // namespace

std::string contact_duration_effect(const Scene& scene, double duration) {
    std::string table = "| collisions.contact_duration | wall s | events | state | period | "
                        "n_1l | n_2l |\n|---|---|---|---|---|---|---|\n";
    for (const double tc : {0.0, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2}) {
        Scene s = scene;
        s.system.restitution.contact_duration = tc;
        std::printf("contact_duration %g ...\n", tc);
        std::fflush(stdout);
        const auto start = std::chrono::steady_clock::now();
        try {
            const Checkpoint c = converge(s, s.initial.seed, {duration}).front();
            const PopulationSummary& p = c.summary;
            const std::string period =
                p.period > 0 ? estimate_text(p.period, p.period_error, "%.0f") : "–";
            table += "| " + number("%g", tc) + " | " + number("%.1f", c.wall) + " | " +
                     number("%.3g", static_cast<double>(c.events)) + " | " + p.state + " | " +
                     period + " | " + mean_text(p.species[kSmall]) + " | " +
                     mean_text(p.species[kLarge]) + " |\n";
        } catch (const RunError& e) {
            table += "| " + number("%g", tc) + " | " + number("%.1f", seconds_since(start)) +
                     " | | stopped: " + e.what() + " | | | |\n";
        }
    }
    return table;
}

namespace {

// |distance - contact distance| at each contact, per event type.
struct Residuals {
    const Simulator* sim = nullptr;
    std::array<std::uint64_t, kEventTypeCount> count{};
    std::array<double, kEventTypeCount> max{}, sum_squares{};

    void add(EventType type, double residual) {
        const int t = static_cast<int>(type);
        ++count[t];
        max[t] = std::max(max[t], std::abs(residual));
        sum_squares[t] += residual * residual;
    }
};

double norm(double x, double y, double z) {
    return std::sqrt(x * x + y * y + z * z);
}

double radius_of(const Simulator& sim, int i) {
    return sim.system().species[sim.species_of(i)].radius;
}

// The smallest gap between a sphere and the walls, divider, hole rim or floor that the
// event names: the feature it touches is the nearest of its kind.
double wall_residual(const Simulator& sim, EventType type, int i) {
    const Container& box = sim.system().container;
    const auto [x, y, z] = sim.position_of(i);
    const double r = radius_of(sim, i), dx = x - box.divider_x();
    double best = 1e300;
    const auto consider = [&](double gap) { best = std::min(best, std::abs(gap)); };
    switch (type) {
    case EventType::SideWall:
        for (const double gap : {x - r, box.length() - x - r, y - r, box.depth - y - r})
            consider(gap);
        break;
    case EventType::Ceiling:
        consider(box.height - z - r);
        break;
    case EventType::Floor:
        consider(z - sim.floor_height() - r);
        break;
    case EventType::DividerFace:
        consider(std::abs(dx) - r);
        break;
    case EventType::HoleEdge:
        for (const double ze : {box.hole_z_min(), box.hole_z_max()})
            consider(norm(dx, 0, z - ze) - r);
        for (const double ye : {box.hole_y_min(), box.hole_y_max()})
            consider(norm(dx, y - ye, 0) - r);
        break;
    case EventType::HoleCorner:
        for (const double ye : {box.hole_y_min(), box.hole_y_max()})
            for (const double ze : {box.hole_z_min(), box.hole_z_max()})
                consider(norm(dx, y - ye, z - ze) - r);
        break;
    default:
        break;
    }
    return best;
}

void observe(const Simulator::CollisionRecord& record, void* user) {
    auto& residuals = *static_cast<Residuals*>(user);
    const Simulator& sim = *residuals.sim;
    if (record.type == EventType::Pair) {
        const auto a = sim.position_of(record.a), b = sim.position_of(record.b);
        residuals.add(record.type, norm(a[0] - b[0], a[1] - b[1], a[2] - b[2]) -
                                       radius_of(sim, record.a) - radius_of(sim, record.b));
    } else {
        residuals.add(record.type, wall_residual(sim, record.type, record.a));
    }
}

} // namespace

std::string contact_residuals(const Scene& scene, double events) {
    struct Case {
        const char* label;
        Drive drive;
    };
    // The scene's own floor, and the two moving floors at the centre of their windows.
    const auto moving = [](DriveKind kind, double vb) {
        return make_drive(kind, {{DriveValue::Vb, vb}, {DriveValue::Amplitude, 1.0}});
    };
    const Case cases[] = {{"scene's drive", scene.system.drive},
                          {"saw-tooth A = 1, V_b = 0.50", moving(DriveKind::SawTooth, 0.50)},
                          {"sinusoidal A = 1, V_b = 0.85", moving(DriveKind::Sinusoidal, 0.85)}};
    std::string table = "| drive | contact | contacts | max \\|d - d_c\\| | rms |\n"
                        "|---|---|---|---|---|\n";
    for (const Case& c : cases) {
        Scene s = scene;
        s.system.drive = c.drive;
        Simulator sim(s.system, s.engine, s.initial);
        sim.advance_to(500); // past the first settling
        Residuals residuals;
        residuals.sim = &sim;
        sim.set_collision_observer(observe, &residuals);
        sim.advance_events(static_cast<std::uint64_t>(events));
        for (int t = 0; t < kEventTypeCount; ++t) {
            if (residuals.count[t] == 0) continue;
            const double n = static_cast<double>(residuals.count[t]);
            table += std::string("| ") + c.label + " | " +
                     std::string(event_type_name(static_cast<EventType>(t))) + " | " +
                     number("%.0f", n) + " | " + number("%.1e", residuals.max[t]) + " | " +
                     number("%.1e", std::sqrt(residuals.sum_squares[t] / n)) + " |\n";
        }
    }
    return table;
}

} // namespace granclock::accuracy
