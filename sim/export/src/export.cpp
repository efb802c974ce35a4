#include "granclock/export.hpp"

#include "granclock/atomic_file.hpp"
#include "granclock/errors.hpp"
#include "granclock/hdf5_wrap.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace granclock {
namespace {

const char* species_name(std::uint8_t species) {
    return species == kSmall ? "small" : "large";
}

std::vector<double> radii(const RunHeader& header) {
    std::vector<double> r;
    for (const std::uint8_t s : header.species)
        r.push_back(header.scene.system.species[s].radius);
    return r;
}

std::vector<double> box_edges(const RunHeader& header) {
    const Container& box = header.scene.system.container;
    return {box.length(), box.depth, box.height};
}

// Writes a text file through `fill` under its partial name; a failed stream is an error.
void write_text_file(const std::string& path, const std::function<void(std::ostream&)>& fill) {
    write_atomically(path, [&](const std::string& partial) {
        std::ofstream out(partial);
        fill(out);
        out.flush();
        if (!out) throw RunError(partial + ": cannot write the file");
    });
}

} // namespace

void write_extended_xyz(const RunReader& run, const std::string& path) {
    const RunHeader& header = run.header();
    const std::vector<double> r = radii(header);
    const std::vector<double> box = box_edges(header);
    write_text_file(path, [&](std::ostream& out) {
        char line[256];
        for (std::size_t k = 0; k < run.frame_count(); ++k) {
            const FrameData frame = run.frame(k);
            out << header.species.size() << '\n';
            std::snprintf(line, sizeof line,
                          "Lattice=\"%.17g 0 0 0 %.17g 0 0 0 %.17g\" pbc=\"F F F\" Time=%.17g "
                          "Properties=type:S:1:pos:R:3:radius:R:1\n",
                          box[0], box[1], box[2], frame.time);
            out << line;
            for (std::size_t i = 0; i < header.species.size(); ++i) {
                // %.9g: a float's every digit, so that the text reads back to the same float.
                std::snprintf(line, sizeof line, "%s %.9g %.9g %.9g %.17g\n",
                              species_name(header.species[i]), frame.positions[3 * i],
                              frame.positions[3 * i + 1], frame.positions[3 * i + 2], r[i]);
                out << line;
            }
        }
    });
}

void write_h5md(const RunReader& run, const std::string& path) {
    const RunHeader& header = run.header();
    const auto n = static_cast<hsize_t>(header.species.size());
    h5::write_file_atomically(path, [&](const h5::Group& root) {
        const h5::Group h5md = root.create_group("h5md");
        h5md.set_numbers<std::int32_t>("version", {1, 1});
        h5md.create_group("author").set_text("name", "granclock");
        const h5::Group creator = h5md.create_group("creator");
        creator.set_text("name", "granclock");
        creator.set_text("version", header.program_version);

        const h5::Group all = root.create_group("particles").create_group("all");
        const h5::Group box = all.create_group("box");
        box.set_numbers<std::int32_t>("dimension", {3});
        box.set_texts("boundary", {"none", "none", "none"});
        const std::vector<double> edges = box_edges(header);
        h5::Dataset::write_array(box, "edges", {3}, edges.data());
        h5::Dataset::write_array(all, "species", {n}, header.species.data());
        const std::vector<double> r = radii(header);
        h5::Dataset::write_array(all, "radius", {n}, r.data());

        const h5::Group position = all.create_group("position");
        h5::Dataset step =
            h5::Dataset::create_rows(position, "step", H5T_NATIVE_INT64, {}, {1024, 0});
        h5::Dataset time =
            h5::Dataset::create_rows(position, "time", H5T_NATIVE_DOUBLE, {}, {1024, 0});
        h5::Dataset value =
            h5::Dataset::create_rows(position, "value", H5T_NATIVE_FLOAT, {n, 3}, {1, 4});
        for (std::size_t k = 0; k < run.frame_count(); ++k) {
            const FrameData frame = run.frame(k);
            const auto index = static_cast<std::int64_t>(k);
            step.append(&index, 1);
            time.append(&frame.time, 1);
            value.append(frame.positions.data(), 1);
        }
    });
}

std::string xdmf_data_path(const std::string& xdmf_path) {
    return xdmf_path + ".h5";
}

namespace {

// The container's edges as line segments: the box's twelve, the divider's outline and the
// hole's, so that the compartments show in a viewer.
struct Segments {
    std::vector<double> points;      // x y z each
    std::vector<std::int32_t> lines; // two point indices each
    std::size_t point_count() const { return points.size() / 3; }
    std::size_t line_count() const { return lines.size() / 2; }
    // A closed outline through the points given.
    void add_loop(const std::vector<std::array<double, 3>>& corners) {
        const auto first = static_cast<std::int32_t>(point_count());
        for (const auto& p : corners)
            points.insert(points.end(), p.begin(), p.end());
        const auto n = static_cast<std::int32_t>(corners.size());
        for (std::int32_t k = 0; k < n; ++k)
            lines.insert(lines.end(), {first + k, first + (k + 1) % n});
    }
};

Segments container_segments(const Container& c) {
    const double L = c.length(), D = c.depth, H = c.height, x = c.divider_x();
    Segments s;
    for (const double z : {0.0, H}) // floor and ceiling outlines
        s.add_loop({{0, 0, z}, {L, 0, z}, {L, D, z}, {0, D, z}});
    for (const double y : {0.0, D}) // the four vertical edges, as two side outlines
        s.add_loop({{0, y, 0}, {L, y, 0}, {L, y, H}, {0, y, H}});
    s.add_loop({{x, 0, 0}, {x, D, 0}, {x, D, H}, {x, 0, H}});
    s.add_loop({{x, c.hole_y_min(), c.hole_z_min()},
                {x, c.hole_y_max(), c.hole_z_min()},
                {x, c.hole_y_max(), c.hole_z_max()},
                {x, c.hole_y_min(), c.hole_z_max()}});
    return s;
}

// What the XDMF file reads: every frame's positions as a dataset of its own (no
// hyperslab: ParaView's Xdmf3 readers load none), the particles' species and radius, and
// the container's lines.
void write_xdmf_data(const RunReader& run, const std::string& path, const Segments& container) {
    const RunHeader& header = run.header();
    const auto n = static_cast<hsize_t>(header.species.size());
    h5::write_file_atomically(path, [&](const h5::Group& root) {
        const h5::Group positions = root.create_group("positions");
        for (std::size_t k = 0; k < run.frame_count(); ++k)
            h5::Dataset::write_array(positions, std::to_string(k), {n, 3},
                                     run.frame(k).positions.data());
        const std::vector<std::int32_t> species(header.species.begin(), header.species.end());
        h5::Dataset::write_array(root, "species", {n}, species.data());
        const std::vector<double> r = radii(header);
        h5::Dataset::write_array(root, "radius", {n}, r.data());
        const h5::Group box = root.create_group("container");
        h5::Dataset::write_array(box, "points", {container.point_count(), 3},
                                 container.points.data());
        h5::Dataset::write_array(box, "lines", {container.line_count(), 2}, container.lines.data());
    });
}

std::string hdf_item(const std::string& dimensions, const char* type, int precision,
                     const std::string& source) {
    return "<DataItem Dimensions=\"" + dimensions + "\" NumberType=\"" + type + "\" Precision=\"" +
           std::to_string(precision) + "\" Format=\"HDF\">" + source + "</DataItem>";
}

// The container's lines as a legacy VTK file, which every ParaView reader opens (the Xdmf3
// readers read only the XDMF file's first grid, the frames).
void write_container_vtk(const Segments& container, const std::string& path) {
    write_text_file(path, [&](std::ostream& out) {
        out << "# vtk DataFile Version 3.0\n"
            << "granclock container: the box, the divider and the hole (lengths in r1)\n"
            << "ASCII\nDATASET POLYDATA\nPOINTS " << container.point_count() << " double\n";
        char line[96];
        for (std::size_t k = 0; k < container.point_count(); ++k) {
            std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", container.points[3 * k],
                          container.points[3 * k + 1], container.points[3 * k + 2]);
            out << line;
        }
        out << "LINES " << container.line_count() << " " << 3 * container.line_count() << "\n";
        for (std::size_t k = 0; k < container.line_count(); ++k)
            out << "2 " << container.lines[2 * k] << " " << container.lines[2 * k + 1] << "\n";
    });
}

} // namespace

std::string container_vtk_path(const std::string& xdmf_path) {
    return std::filesystem::path(xdmf_path).replace_extension(".container.vtk").string();
}

void write_xdmf(const RunReader& run, const std::string& path) {
    namespace fs = std::filesystem;
    const RunHeader& header = run.header();
    const std::string n = std::to_string(header.species.size());
    const std::string data = fs::path(xdmf_data_path(path)).filename().string();
    const Segments container = container_segments(header.scene.system.container);
    write_xdmf_data(run, xdmf_data_path(path), container);
    write_container_vtk(container, container_vtk_path(path));
    const std::vector<double> times = run.frame_times();
    write_text_file(path, [&](std::ostream& out) {
        out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
            << "  <Grid Name=\"" << header.scene.name
            << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
        for (std::size_t k = 0; k < times.size(); ++k) {
            char time[32];
            std::snprintf(time, sizeof time, "%.17g", times[k]);
            out << "   <Grid Name=\"frame " << k << "\" GridType=\"Uniform\">\n"
                << "    <Time Value=\"" << time << "\"/>\n"
                << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
                << "    <Geometry GeometryType=\"XYZ\">"
                << hdf_item(n + " 3", "Float", 4, data + ":/positions/" + std::to_string(k))
                << "</Geometry>\n"
                << "    <Attribute Name=\"species\" AttributeType=\"Scalar\" Center=\"Node\">"
                << hdf_item(n, "Int", 4, data + ":/species") << "</Attribute>\n"
                << "    <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">"
                << hdf_item(n, "Float", 8, data + ":/radius") << "</Attribute>\n"
                << "   </Grid>\n";
        }
        const std::string points = std::to_string(container.point_count());
        const std::string lines = std::to_string(container.line_count());
        out << "  </Grid>\n"
            << "  <Grid Name=\"container\" GridType=\"Uniform\">\n"
            << "   <Topology TopologyType=\"Polyline\" NodesPerElement=\"2\" NumberOfElements=\""
            << lines << "\">" << hdf_item(lines + " 2", "Int", 4, data + ":/container/lines")
            << "</Topology>\n"
            << "   <Geometry GeometryType=\"XYZ\">"
            << hdf_item(points + " 3", "Float", 8, data + ":/container/points")
            << "</Geometry>\n  </Grid>\n </Domain>\n</Xdmf>\n";
    });
}

void write_counts_csv(const RunReader& run, const std::string& path) {
    const std::vector<Counts> counts = run.counts();
    write_text_file(path, [&](std::ostream& out) {
        out << "time,small_left,small_right,large_left,large_right\n";
        char line[128];
        for (const Counts& c : counts) {
            std::snprintf(line, sizeof line, "%.17g,%d,%d,%d,%d\n", c.time, c.left[kSmall],
                          c.right[kSmall], c.left[kLarge], c.right[kLarge]);
            out << line;
        }
    });
}

} // namespace granclock
