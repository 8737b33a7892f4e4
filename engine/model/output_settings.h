#pragma once
#include <string>

namespace rehab {

// What a run writes into its output folder.
struct OutputSettings {
  std::string directory;          // empty: chosen by the command
  bool timeseries = true;         // timeseries.csv
  bool metrics = true;            // metrics.json
  bool reference = true;          // reference.csv (fitted reference)
  bool motion = false;            // motion.mot / pressures.sto (OpenSim)
  bool plots = false;             // PNG/SVG plots
  bool report = false;            // report.html
  bool frames = false;            // PNG frames (OSMesa)
  int frame_width_px = 640;
  int frame_height_px = 480;
  double frame_rate_Hz = 25.0;
};

}  // namespace rehab
