// `jodtune tune-all`: every mesh in a folder tree, one report each plus a summary CSV. Resumable
// (a mesh whose report exists is skipped) and robust (a broken file is reported, the rest go on).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "tuner/tune.h"

namespace jt::tuner {

struct BatchOptions {
  TuneOptions tune;
  std::string out_dir;
  unsigned jobs = 1;  // meshes tuned at once (each also scores its candidates in parallel)
  // Write each chosen candidate under out_dir (tuned_name), not just its report.
  bool write_files = true;
  bool best_effort = false;  // write the best candidate even when none is within budget
};

struct BatchEntry {
  std::string mesh;    // path as found
  std::string report;  // report path inside out_dir
  std::string output;  // tuned file inside out_dir (empty with write_files off)
  std::string status;  // "tuned", "skipped" (report existed), "failed"
  std::string error;   // for failed
  double seconds = 0.0;
};

// Files with a mesh extension (obj, ply, off, stl, gltf, glb, drc) under dir, sorted, skipping
// anything inside `exclude` (the output folder when it lies under dir).
std::vector<std::string> find_meshes(const std::string& dir, const std::string& exclude = "");

// The report file for a mesh: its path relative to dir with '/' turned into "__", plus ".json".
std::string report_name(const std::string& dir, const std::string& mesh);

// The tuned file for a mesh: its path relative to dir, mirrored under the output folder; a glTF asset
// keeps its name (.glb or .gltf), any other mesh becomes <stem>.glb.
std::string tuned_name(const std::string& dir, const std::string& mesh);

// Tunes every mesh, writes <out_dir>/<report_name> for each and <out_dir>/summary.csv (built from
// every report present, so a resumed run's summary covers the earlier runs too). `on_done` is
// called once per mesh as it finishes, from worker threads but never concurrently.
std::vector<BatchEntry> tune_all(const std::string& dir, const BatchOptions& options,
                                 const std::function<void(const BatchEntry&)>& on_done = nullptr);

}  // namespace jt::tuner
