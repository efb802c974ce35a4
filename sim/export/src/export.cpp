#include "granclock/export.hpp"

#include "granclock/atomic_file.hpp"
#include "granclock/errors.hpp"
#include "granclock/hdf5_wrap.hpp"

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

void write_xdmf(const RunReader& run, const std::string& run_path, const std::string& path) {
    namespace fs = std::filesystem;
    const RunHeader& header = run.header();
    const std::size_t n = header.species.size(), frames = run.frame_count();
    const fs::path folder = fs::absolute(path).parent_path();
    const std::string file = fs::relative(fs::absolute(run_path), folder).string();
    const std::vector<double> times = run.frame_times();
    write_text_file(path, [&](std::ostream& out) {
        out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
            << "  <Grid Name=\"" << header.scene.name
            << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
        for (std::size_t k = 0; k < frames; ++k) {
            char time[32];
            std::snprintf(time, sizeof time, "%.17g", times[k]);
            out << "   <Grid Name=\"frame " << k << "\" GridType=\"Uniform\">\n"
                << "    <Time Value=\"" << time << "\"/>\n"
                << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
                << "    <Geometry GeometryType=\"XYZ\">\n"
                << "     <DataItem ItemType=\"HyperSlab\" Dimensions=\"1 " << n << " 3\">\n"
                << "      <DataItem Dimensions=\"3 3\" Format=\"XML\">" << k << " 0 0 1 1 1 1 " << n
                << " 3</DataItem>\n"
                << "      <DataItem Dimensions=\"" << frames << " " << n
                << " 3\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">" << file
                << ":/frames/positions</DataItem>\n"
                << "     </DataItem>\n    </Geometry>\n"
                << "    <Attribute Name=\"species\" AttributeType=\"Scalar\" Center=\"Node\">\n"
                << "     <DataItem Dimensions=\"" << n
                << "\" NumberType=\"UChar\" Precision=\"1\" Format=\"HDF\">" << file
                << ":/particles/species</DataItem>\n    </Attribute>\n"
                << "    <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">\n"
                << "     <DataItem Dimensions=\"" << n
                << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << file
                << ":/particles/radius</DataItem>\n    </Attribute>\n"
                << "   </Grid>\n";
        }
        out << "  </Grid>\n </Domain>\n</Xdmf>\n";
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
