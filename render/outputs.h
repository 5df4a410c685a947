// Where a run's video and stills go and what they are called: plain path logic (no GL, no
// OpenCV), shared by the renderer and the batch loader, which refuses two runs writing one file.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/config.h"

namespace battswarm {

// The folder a run's frames and video go to: render.dir (relative to run_dir unless absolute)
// or run_dir itself.
std::filesystem::path render_output_dir(const RunConfig& cfg, const std::filesystem::path& run_dir);

// File name of the still for simulated time t: frame_<t, zero-padded, 2 decimals>.png
// ("frame_000012.50.png"), with more decimals when 2 would not give t back ("frame_000005.001.png"),
// so that two distinct times never share a name.
std::string still_name(double time_s);

// The still times a run renders: render.frames_at_s sorted, each distinct time once.
std::vector<double> still_times(const RunConfig& cfg);

// Claims, run by run, the files a batch's runs render, to refuse two runs writing one file
// (a shared absolute render.dir, or a relative one that leaves the run's folder).
class RenderOutputClaims {
 public:
  // Claims the video and stills of the batch's run `id` (its folder is runs/<id> in the batch
  // folder). Returns a message naming the file and both runs when an earlier run writes it too.
  std::optional<std::string> claim(const RunConfig& cfg, const std::string& id);

 private:
  struct Folder {
    std::string first_id;                      // the first run rendering into the folder
    bool first_video = false;
    std::vector<double> first_stills;
    std::map<std::string, std::string> owner;  // file name -> run id, once a second run comes
  };
  std::map<std::string, Folder> folders_;  // normalised folder -> who writes what there
};

}  // namespace battswarm
