// granclock export: a run's frames for OVITO and ASE (extended XYZ), H5MD readers and
// ParaView (XDMF on the run file).
#include "commands.hpp"
#include "file_names.hpp"

#include "granclock/export.hpp"
#include "granclock/input_file.hpp"

#include <cstdio>
#include <memory>

namespace granclock::cli {
namespace {

struct ExportArgs {
    std::string run_file, xyz, h5md, xdmf;
};

int export_command(const ExportArgs& a) {
    if (a.xyz.empty() && a.h5md.empty() && a.xdmf.empty())
        throw InputError("export: give at least one of --xyz, --h5md and --xdmf");
    if (!a.xyz.empty()) require_extension("--xyz", a.xyz, "extended XYZ", {".xyz", ".extxyz"});
    if (!a.h5md.empty()) require_extension("--h5md", a.h5md, "H5MD", {".h5md", ".h5"});
    if (!a.xdmf.empty()) require_extension("--xdmf", a.xdmf, "XDMF", {".xdmf", ".xmf"});
    require_separate_outputs({{"run file", a.run_file}},
                             {{"--xyz", a.xyz}, {"--h5md", a.h5md}, {"--xdmf", a.xdmf}});
    const RunReader run(a.run_file);
    if (run.frame_count() == 0)
        throw InputError(a.run_file + ": the run stored no frames (set output.frame_interval)");
    const auto wrote = [&](const std::string& path) {
        std::printf("granclock: wrote %s (%zu frames)\n", path.c_str(), run.frame_count());
    };
    if (!a.xyz.empty()) write_extended_xyz(run, a.xyz), wrote(a.xyz);
    if (!a.h5md.empty()) write_h5md(run, a.h5md), wrote(a.h5md);
    if (!a.xdmf.empty()) write_xdmf(run, a.run_file, a.xdmf), wrote(a.xdmf);
    return 0;
}

} // namespace

void register_export(CLI::App& app, Command& chosen) {
    auto args = std::make_shared<ExportArgs>();
    CLI::App* command = app.add_subcommand(
        "export", "a run's frames for other tools: extended XYZ (OVITO, ASE), H5MD, XDMF "
                  "(ParaView); docs/export.md");
    command->add_option("run", args->run_file, "run file (.h5) with frames")->required();
    command->add_option("--xyz", args->xyz, "extended XYZ file to write (.xyz)");
    command->add_option("--h5md", args->h5md, "H5MD file to write (.h5md)");
    command->add_option("--xdmf", args->xdmf,
                        "XDMF file to write (.xdmf), reading the run file where it is");
    command->callback([&chosen, args] { chosen = [args] { return export_command(*args); }; });
}

} // namespace granclock::cli
