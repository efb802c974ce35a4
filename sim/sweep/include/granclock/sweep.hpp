// Sweeps: one base scene run at every point of a grid of scene keys (docs/sweeps.md).
// A sweep file names the base scene, the axes of the grid and the replica axes (seeds,
// initial distributions) whose runs at one grid point are combined into one state.
// This header reads sweep files into points; sweep_results.hpp holds their outcomes.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace granclock {

// One value of an axis: the scene keys it sets (as --set assignments) and the numbers
// the results table shows for it.
struct AxisValue {
    std::vector<std::string> assignments;                   // "drive.vb=0.48", ...
    std::vector<std::pair<std::string, double>> parameters; // ("drive.vb", 0.48), ...
    std::string label;                                      // in point names: "vb0.48"
};

struct Axis {
    std::string name; // as in the sweep file: a scene key, "phi2", or a table of keys
    std::vector<AxisValue> values;
};

// One run of the sweep: the base scene with the assignments of one value of every axis.
struct SweepPoint {
    int index = 0;                                          // 0-based, in sweep order
    int cell = 0;                                           // its grid point (replicas share it)
    std::string name;                                       // run file name, from its labels
    std::vector<std::string> assignments;                   // applied to the base scene
    std::vector<std::pair<std::string, double>> parameters; // every axis's numbers
};

struct SweepAnalysis {
    double transient = 0.2; // share of each run left out (docs/states.md)
    int min_periods = 15;   // full oscillations needed to call OSC or d-OSC
};

struct Sweep {
    std::string file;   // the sweep file
    std::string scene;  // the base scene (a path relative to the sweep file is resolved)
    std::string folder; // where runs, results and logs go
    std::vector<Axis> axes;
    std::vector<Axis> replicas;
    SweepAnalysis analysis;
    std::vector<SweepPoint> points; // grid (axes) outside, replicas inside
    int cells = 0;                  // grid points
};

// Reads and checks a sweep file: its keys, ranges and lists, and that the base scene
// with every point's assignments is a valid scene. Throws InputError naming the file and
// the key.
Sweep read_sweep(const std::string& path);

// Where a point's run file and outcome live inside the sweep folder.
std::string point_run_path(const Sweep& sweep, const SweepPoint& point);
std::string point_result_path(const Sweep& sweep, const SweepPoint& point);
std::string point_log_path(const Sweep& sweep, const SweepPoint& point);

} // namespace granclock
