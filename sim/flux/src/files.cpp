// Output files of the flux model: time series (HDF5 or CSV) and the flow diagram (HDF5).
// Each is written under its partial name and renamed once complete.
#include "granclock/atomic_file.hpp"
#include "granclock/errors.hpp"
#include "granclock/flux_io.hpp"
#include "granclock/hdf5_wrap.hpp"

#include <fstream>
#include <functional>

namespace granclock::flux {
namespace {

void write_dataset(const h5::Group& parent, const std::string& name,
                   const std::vector<double>& data, std::vector<hsize_t> shape = {}) {
    if (shape.empty()) shape = {data.size()};
    h5::Dataset::write_array(parent, name, shape, data.data());
}

void write_parameters(const h5::Group& group, const FluxModel& model) {
    const nlohmann::json j = to_json(model.parameters(), model);
    for (const auto& [key, value] : j.items())
        if (value.is_number()) group.set_number(key, value.get<double>());
}

void with_hdf5_file(const std::string& path, const std::function<void(const h5::Group&)>& fill) {
    h5::write_file_atomically(path, fill);
}

// The four fractions of a trajectory as columns.
std::array<std::vector<double>, 4> columns(const Trajectory& t) {
    std::array<std::vector<double>, 4> c;
    for (const State& n : t.n) {
        c[0].push_back(n[0]);
        c[1].push_back(1 - n[0]);
        c[2].push_back(n[1]);
        c[3].push_back(1 - n[1]);
    }
    return c;
}

void write_csv(const std::string& partial, const FluxModel& model, const AttractorRun& run) {
    std::ofstream out(partial);
    if (!out) throw RunError("cannot write " + partial);
    out.precision(12);
    const nlohmann::json parameters = to_json(model.parameters(), model);
    for (const auto& [key, value] : parameters.items())
        out << "# " << key << " = " << value.dump() << '\n';
    out << "# state = " << to_string(run.attractor.state)
        << "\n# method = " << to_string(run.trajectory.method) << "\ntime,n1l,n1r,n2l,n2r\n";
    for (std::size_t k = 0; k < run.trajectory.n.size(); ++k) {
        const State& n = run.trajectory.n[k];
        out << run.trajectory.time[k] << ',' << n[0] << ',' << 1 - n[0] << ',' << n[1] << ','
            << 1 - n[1] << '\n';
    }
    if (!out.flush()) throw RunError("cannot write " + partial);
}

std::vector<double> flatten(const std::vector<std::vector<double>>& rows) {
    std::vector<double> flat;
    for (const auto& row : rows)
        flat.insert(flat.end(), row.begin(), row.end());
    return flat;
}

void write_points(const h5::Group& parent, const std::string& name,
                  const std::vector<State>& points) {
    const h5::Group g = parent.create_group(name);
    std::vector<double> n1r, n2r;
    for (const State& p : points) {
        n1r.push_back(p[0]);
        n2r.push_back(p[1]);
    }
    write_dataset(g, "n1r", n1r);
    write_dataset(g, "n2r", n2r);
}

} // namespace

void write_time_series(const std::string& path, const FluxModel& model, const AttractorRun& run) {
    if (path.ends_with(".csv")) {
        write_atomically(path, [&](const std::string& partial) { write_csv(partial, model, run); });
        return;
    }
    with_hdf5_file(path, [&](const h5::Group& file) {
        const h5::Group g = file.create_group("model");
        write_parameters(g, model);
        g.set_text("state", to_string(run.attractor.state));
        g.set_text("method", to_string(run.trajectory.method));
        g.set_number("period", run.attractor.state == Regime::OSC ? run.attractor.period : 0.0);
        write_dataset(g, "time", run.trajectory.time);
        const auto c = columns(run.trajectory);
        for (std::size_t k = 0; k < kPopulationNames.size(); ++k)
            write_dataset(g, std::string(kPopulationNames[k]), c[k]);
    });
}

void write_flow_diagram(const std::string& path, const FluxModel& model, const FlowDiagram& f) {
    with_hdf5_file(path, [&](const h5::Group& file) {
        const h5::Group top = file.create_group("flow");
        write_parameters(top, model);
        const hsize_t size = f.axis.size();
        write_dataset(top, "n1r", f.axis);
        write_dataset(top, "n2r", f.axis);
        write_dataset(top, "dn1l_dt", flatten(f.dn1l_dt), {size, size});
        write_dataset(top, "dn2r_dt", flatten(f.dn2r_dt), {size, size});
        write_points(top, "small_nullcline", f.small_nullcline);
        write_points(top, "large_nullcline", f.large_nullcline);
        const h5::Group trajectories = top.create_group("trajectories");
        for (std::size_t k = 0; k < f.trajectories.size(); ++k) {
            const h5::Group t = trajectories.create_group(std::to_string(k));
            const auto c = columns(f.trajectories[k]);
            write_dataset(t, "time", f.trajectories[k].time);
            write_dataset(t, "n1r", c[1]);
            write_dataset(t, "n2r", c[3]);
        }
        const h5::Group fixed = top.create_group("fixed_points");
        std::vector<double> n1r, n2r, stable;
        for (const FixedPoint& fp : f.fixed_points) {
            n1r.push_back(1 - fp.n[0]);
            n2r.push_back(1 - fp.n[1]);
            stable.push_back(is_stable(fp.stability) ? 1.0 : 0.0);
        }
        write_dataset(fixed, "n1r", n1r);
        write_dataset(fixed, "n2r", n2r);
        write_dataset(fixed, "stable", stable);
    });
}

} // namespace granclock::flux
