#pragma once
// Pictures of a clip's analysis as SVG: the feature curve (the paper's Fig. 2) and key-pose
// strips. `mocapkf plot` writes them as files; `mocapkf browse` inlines them in its pages. The
// drawing works on plain data (curve samples, poses in skeleton heights), so it does not care
// whether that came from a fresh analysis or from the index.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "analysis/analyse.hpp"
#include "motion/clip.hpp"

namespace mocapkf::report {

// ---- Feature curve --------------------------------------------------------------------------

// One method's key frames, drawn as asterisks on the curve (the first set) or as a tick row
// under it (the others).
struct KeyMarks {
  std::string method;
  std::vector<int> frames;  // analysed frames
};

struct CurveData {
  std::vector<int> frames;        // sample positions (analysed frames), sorted
  std::vector<double> smoothed;   // the Lowess curve at `frames`
  std::vector<double> projected;  // the unsmoothed curve at `frames`, or empty
  std::vector<int> candidates;    // extrema, analysed frames
  Eigen::MatrixXd distances;      // 9 × T raw distances at every frame, or empty
  int analysed_frames = 0;
  double explained_variance = 0.0;
};

struct CurvePlotOptions {
  std::string title;            // usually the clip's file name
  bool with_distances = false;  // the nine raw distances in small panels under the curve
  int width = 960;
  bool standalone = true;  // an SVG file (XML prolog, white background) or inline markup
  // Frames left out at the start: the axis is labelled in file frames (analysed frame + this),
  // the numbering a person reads everywhere else.
  int first_frame = 0;
};

// The paper's Fig. 2: the smoothed feature curve (and the unsmoothed one, faint), the
// candidates (circles) and marks[0]'s key frames (asterisks), with axes, ticks, legend and
// title; every further KeyMarks is a row of ticks in its method's colour below the curve.
std::string feature_curve_svg(const CurveData& curve, const std::vector<KeyMarks>& marks, double frame_time,
                              const CurvePlotOptions& options);

// The same for a fresh analysis (made with keep_curve = true), marking `method`'s key frames.
std::string feature_curve_svg(const analysis::ClipAnalysis& analysis, std::size_t method, double frame_time,
                              const CurvePlotOptions& options);

// ---- Key poses ------------------------------------------------------------------------------

struct Pose {
  int frame = 0;  // the label: file frame number
  double seconds = 0.0;
  std::vector<double> xyz;  // x, y, z per joint, in skeleton heights; y is up
};

// Screen x = ax·x + az·z (a horizontal unit vector); screen y is the world's y.
struct Camera {
  double ax = 1.0, az = 0.0;
};

// The camera for a clip: it looks across the horizontal direction the poses spread along most
// (the root's path, or the limbs' spread when the root stays put), so a walk or a forward jump
// is seen from the side.
Camera side_camera(const std::vector<Pose>& poses);

struct PoseStripOptions {
  std::string title;  // empty: no title line
  std::string colour = "#333";
  double cell = 120;   // px per figure
  int columns = 8;     // figures per row
  bool labels = true;  // frame number and time under each figure
  bool standalone = true;
};

// A strip of stick figures, one per pose, all with one camera and one scale. Figures share the
// floor line (the lowest point of any pose), so a jump is seen in the air; each is centred on
// its own root. Each figure is a <g class="pose" data-frame="N">.
std::string key_poses_svg(const std::vector<int>& parents, const std::vector<Pose>& poses, const Camera& camera,
                          const PoseStripOptions& options);

// Poses of a clip at `frames` (file frames), by forward kinematics.
std::vector<Pose> clip_poses(const motion::Clip& clip, const std::vector<int>& frames);
std::vector<int> parents_of(const motion::Skeleton& skeleton);

// ---- Shared ---------------------------------------------------------------------------------

// One colour per method, the same on every page and plot.
std::string method_colour(const std::string& method);

// Escapes &, <, >, " for SVG text and attributes.
std::string xml_escape(const std::string& text);

}  // namespace mocapkf::report
