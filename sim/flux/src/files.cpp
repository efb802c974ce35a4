// Output files of the flux model: time series (HDF5 or CSV) and the flow diagram (HDF5).
// Each is written to PATH.tmp and renamed once complete.
#include "granclock/errors.hpp"
#include "granclock/flux_io.hpp"

#include <hdf5.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

namespace granclock::flux {
namespace {

// An HDF5 identifier closed by its own close function.
class Handle {
  public:
    Handle(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
        if (id_ < 0) throw RunError("HDF5: cannot create " + what);
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() { close_(id_); }
    operator hid_t() const { return id_; }

  private:
    hid_t id_;
    herr_t (*close_)(hid_t);
};

Handle group(hid_t parent, const std::string& name) {
    return {H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
            "group " + name};
}

void write_dataset(hid_t parent, const std::string& name, const std::vector<double>& data,
                   std::vector<hsize_t> dims = {}) {
    if (dims.empty()) dims = {data.size()};
    Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose,
                 "dataspace of " + name);
    Handle set(H5Dcreate2(parent, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT,
                          H5P_DEFAULT),
               H5Dclose, "dataset " + name);
    if (!data.empty() &&
        H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
        throw RunError("HDF5: cannot write dataset " + name);
}

void write_attribute(hid_t object, const std::string& name, double value) {
    Handle space(H5Screate(H5S_SCALAR), H5Sclose, "scalar dataspace");
    Handle attr(
        H5Acreate2(object, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose, "attribute " + name);
    H5Awrite(attr, H5T_NATIVE_DOUBLE, &value);
}

void write_attribute(hid_t object, const std::string& name, const std::string& value) {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
    H5Tset_size(type, value.size() + 1);
    Handle space(H5Screate(H5S_SCALAR), H5Sclose, "scalar dataspace");
    Handle attr(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                "attribute " + name);
    H5Awrite(attr, type, value.c_str());
}

void write_parameters(hid_t object, const FluxModel& model) {
    const nlohmann::json j = to_json(model.parameters(), model);
    for (const auto& [key, value] : j.items())
        if (value.is_number()) write_attribute(object, key, value.get<double>());
}

// Calls `fill` on PATH.tmp, then renames it to PATH; removes the temporary on failure.
void write_atomically(const std::string& path,
                      const std::function<void(const std::string&)>& fill) {
    const std::string tmp = path + ".tmp";
    try {
        fill(tmp);
        std::filesystem::rename(tmp, path);
    } catch (...) {
        std::remove(tmp.c_str());
        throw;
    }
}

void with_hdf5_file(const std::string& path, const std::function<void(hid_t)>& fill) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); // failures are reported as exceptions
    write_atomically(path, [&](const std::string& tmp) {
        Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
                    "file " + tmp + " (is the folder there and writable?)");
        fill(file);
    });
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

void write_csv(const std::string& tmp, const FluxModel& model, const AttractorRun& run) {
    std::ofstream out(tmp);
    if (!out) throw RunError("cannot write " + tmp);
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
    if (!out.flush()) throw RunError("cannot write " + tmp);
}

std::vector<double> flatten(const std::vector<std::vector<double>>& rows) {
    std::vector<double> flat;
    for (const auto& row : rows)
        flat.insert(flat.end(), row.begin(), row.end());
    return flat;
}

void write_points(hid_t parent, const std::string& name, const std::vector<State>& points) {
    Handle g = group(parent, name);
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
        write_atomically(path, [&](const std::string& tmp) { write_csv(tmp, model, run); });
        return;
    }
    with_hdf5_file(path, [&](hid_t file) {
        Handle g = group(file, "model");
        write_parameters(g, model);
        write_attribute(g, "state", to_string(run.attractor.state));
        write_attribute(g, "method", to_string(run.trajectory.method));
        write_attribute(g, "period",
                        run.attractor.state == Regime::OSC ? run.attractor.period : 0.0);
        write_dataset(g, "time", run.trajectory.time);
        const auto c = columns(run.trajectory);
        const char* names[] = {"n1l", "n1r", "n2l", "n2r"};
        for (int k = 0; k < 4; ++k)
            write_dataset(g, names[k], c[k]);
    });
}

void write_flow_diagram(const std::string& path, const FluxModel& model, const FlowDiagram& f) {
    with_hdf5_file(path, [&](hid_t file) {
        Handle top = group(file, "flow");
        write_parameters(top, model);
        const hsize_t size = f.axis.size();
        write_dataset(top, "n1r", f.axis);
        write_dataset(top, "n2r", f.axis);
        write_dataset(top, "dn1l_dt", flatten(f.dn1l_dt), {size, size});
        write_dataset(top, "dn2r_dt", flatten(f.dn2r_dt), {size, size});
        write_points(top, "small_nullcline", f.small_nullcline);
        write_points(top, "large_nullcline", f.large_nullcline);
        Handle trajectories = group(top, "trajectories");
        for (std::size_t k = 0; k < f.trajectories.size(); ++k) {
            Handle t = group(trajectories, std::to_string(k));
            const auto c = columns(f.trajectories[k]);
            write_dataset(t, "time", f.trajectories[k].time);
            write_dataset(t, "n1r", c[1]);
            write_dataset(t, "n2r", c[3]);
        }
        Handle fixed = group(top, "fixed_points");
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
