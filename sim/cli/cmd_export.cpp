// granclock export: a run's frames for OVITO and ASE (extended XYZ), H5MD readers and
// ParaView (XDMF on the run file); its count series as CSV.
#include "commands.hpp"
#include "file_names.hpp"
#include "granclock/text_format.hpp"

#include "granclock/export.hpp"
#include "granclock/input_file.hpp"

#include <cstdio>
#include <memory>

namespace granclock::cli {
namespace {

struct ExportArgs {
    std::string run_file, xyz, h5md, xdmf, counts;
    bool wants_frames() const { return !xyz.empty() || !h5md.empty() || !xdmf.empty(); }
};

void check_outputs(const ExportArgs& a) {
    if (!a.wants_frames() && a.counts.empty())
        throw InputError("export: give at least one of --xyz, --h5md, --xdmf and --counts");
    if (!a.xyz.empty()) require_extension("--xyz", a.xyz, "extended XYZ", {".xyz", ".extxyz"});
    if (!a.h5md.empty()) require_extension("--h5md", a.h5md, "H5MD", {".h5md", ".h5"});
    if (!a.xdmf.empty()) require_extension("--xdmf", a.xdmf, "XDMF", {".xdmf", ".xmf"});
    if (!a.counts.empty()) require_extension("--counts", a.counts, "the count series", {".csv"});
    require_separate_outputs(
        {{"run file", a.run_file}},
        {{"--xyz", a.xyz},
         {"--h5md", a.h5md},
         {"--xdmf", a.xdmf},
         {"--xdmf's data", a.xdmf.empty() ? "" : xdmf_data_path(a.xdmf)},
         {"--xdmf's container", a.xdmf.empty() ? "" : container_vtk_path(a.xdmf)},
         {"--counts", a.counts}});
}

int export_command(const ExportArgs& a) {
    check_outputs(a);
    const RunReader run(a.run_file);
    if (a.wants_frames() && run.frame_count() == 0)
        throw InputError(a.run_file + ": the run stored no frames (set output.frame_interval)");
    const std::size_t samples = a.counts.empty() ? 0 : run.counts().size();
    if (!a.counts.empty() && samples == 0)
        throw InputError(a.run_file + ": the run stored no counts (set output.count_interval)");
    const auto wrote = [&](const std::string& path) {
        std::printf("granclock: wrote %s (%s)\n", path.c_str(),
                    count_of(static_cast<long long>(run.frame_count()), "frame").c_str());
    };
    if (!a.xyz.empty()) write_extended_xyz(run, a.xyz), wrote(a.xyz);
    if (!a.h5md.empty()) write_h5md(run, a.h5md), wrote(a.h5md);
    if (!a.xdmf.empty())
        write_xdmf(run, a.xdmf),
            wrote(a.xdmf + ", " + xdmf_data_path(a.xdmf) + " and " + container_vtk_path(a.xdmf));
    if (!a.counts.empty()) {
        write_counts_csv(run, a.counts);
        std::printf("granclock: wrote %s (%s)\n", a.counts.c_str(),
                    count_of(static_cast<long long>(samples), "count sample").c_str());
    }
    return 0;
}

} // namespace

void register_export(CLI::App& app, Command& chosen) {
    auto args = std::make_shared<ExportArgs>();
    CLI::App* command = app.add_subcommand(
        "export", "a run's frames for other tools: extended XYZ (OVITO, ASE), H5MD, XDMF "
                  "(ParaView); its count series as CSV; docs/export.md");
    command->add_option("run", args->run_file, "run file (.h5) with frames")->required();
    command->add_option("--xyz", args->xyz, "extended XYZ file to write (.xyz)");
    command->add_option("--h5md", args->h5md, "H5MD file to write (.h5md)");
    command->add_option("--xdmf", args->xdmf,
                        "XDMF file to write (.xdmf), with its data in FILE.xdmf.h5 beside it");
    command->add_option("--counts", args->counts,
                        "CSV file of the count series to write (.csv): time, small_left, "
                        "small_right, large_left, large_right (docs/export.md)");
    command->callback([&chosen, args] { chosen = [args] { return export_command(*args); }; });
}

} // namespace granclock::cli
