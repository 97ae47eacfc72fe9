#include "sources/tum_rgbd_source.hpp"

#include "sources/camera_info.hpp"
#include "sources/depth_png.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace armsight::sources {
namespace fs = std::filesystem;

namespace {

/// The folder's name as a camera name: the characters a file name may hold (config::IsSafeName's
/// rules: letters, digits, '_', '-', '.'; at most 100), others replaced by '_'.
std::string CameraName(const fs::path& folder) {
  std::string name = fs::weakly_canonical(folder).filename().string();
  for (char& c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) c = '_';
  }
  if (name.size() > 100) name.resize(100);
  if (name.empty() || name == "." || name == "..") name = "tum";
  return name;
}

class TumRgbdSource : public FrameSource {
 public:
  TumRgbdSource(const std::string& folder, const SourceOptions& options)
      : root_(folder), frames_(ReadTumDepthList(folder)), next_(options.start_frame) {
    SourceCamera c;
    c.name = CameraName(root_);
    const auto given = options.camera_info.find(c.name);
    if (given != options.camera_info.end()) {  // --camera-info replaces the folder's own
      c.intrinsics = ReadCameraInfo(given->second);
    } else if (fs::exists(root_ / "camera_info.yaml")) {
      c.intrinsics = ReadCameraInfo((root_ / "camera_info.yaml").string());
    } else {
      throw std::runtime_error(
          "dir:" + folder +
          ": a TUM RGB-D sequence (depth.txt) without intrinsics: put a camera_info.yaml "
          "(ROS format) into the folder or pass --camera-info " +
          c.name + "=FILE (the sequences' intrinsics differ: freiburg1, 2, 3)");
    }
    const long n = static_cast<long>(frames_.size());
    if (options.start_frame < 0 || options.start_frame >= n) {
      throw std::runtime_error("dir:" + folder + ": start frame " +
                               std::to_string(options.start_frame) + " is out of range 0.." +
                               std::to_string(n - 1));
    }
    c.frames = n - options.start_frame;
    // The nominal rate from the time stamps (TUM sequences are 30 Hz with gaps).
    const double span = frames_.back().time - frames_.front().time;
    c.rate_hz = n > 1 && span > 0 ? static_cast<double>(n - 1) / span : 30.0;
    cameras_.push_back(c);
  }

  std::string Describe() const override { return "dir:" + root_.string(); }
  const std::vector<SourceCamera>& Cameras() const override { return cameras_; }

  std::optional<double> PeekTime() const override {
    if (next_ >= static_cast<long>(frames_.size())) return std::nullopt;
    return frames_[static_cast<size_t>(next_)].time;
  }
  bool Skip() override {
    if (next_ >= static_cast<long>(frames_.size())) return false;
    ++next_;
    return true;
  }
  std::optional<FrameSet> Next() override {
    if (next_ >= static_cast<long>(frames_.size())) return std::nullopt;
    const long k = next_++;
    const TumDepthEntry& e = frames_[static_cast<size_t>(k)];
    const SourceCamera& c = cameras_.front();
    DepthFrame f;
    f.camera = c.name;
    f.intrinsics = c.intrinsics;
    f.time = e.time;
    try {
      f.depth = ReadDepthPng(e.file, kTumMetresPerUnit, "5000 per metre", c.intrinsics.width,
                             c.intrinsics.height);
    } catch (const std::runtime_error& err) {
      throw std::runtime_error((root_ / "depth.txt").string() + ":" + std::to_string(e.line) +
                               ": " + err.what());
    }
    FrameSet set;
    set.index = k;
    set.time = e.time;
    set.frames.push_back(std::move(f));
    return set;
  }

 private:
  fs::path root_;
  std::vector<TumDepthEntry> frames_;
  std::vector<SourceCamera> cameras_;
  long next_ = 0;
};

}  // namespace

bool IsTumRgbdFolder(const std::string& folder) {
  return fs::is_regular_file(fs::path(folder) / "depth.txt");
}

std::vector<TumDepthEntry> ReadTumDepthList(const std::string& folder) {
  const std::string list = (fs::path(folder) / "depth.txt").string();
  std::ifstream f(list);
  if (!f) throw std::runtime_error(list + ": cannot read");
  std::vector<TumDepthEntry> out;
  std::string text;
  for (int line = 1; std::getline(f, text); ++line) {
    if (!text.empty() && text.back() == '\r') text.pop_back();  // written on Windows
    const size_t first = text.find_first_not_of(" \t");
    if (first == std::string::npos || text[first] == '#') continue;
    const std::string at = list + ":" + std::to_string(line) + ": ";
    std::istringstream s(text);
    std::string stamp, file, extra;
    if (!(s >> stamp >> file) || (s >> extra))
      throw std::runtime_error(at + "expected 'timestamp filename', got '" + text + "'");
    TumDepthEntry e;
    size_t used = 0;
    try {
      e.time = std::stod(stamp, &used);
    } catch (const std::exception&) { used = 0; }
    if (used != stamp.size() || !std::isfinite(e.time))
      throw std::runtime_error(at + "time stamp '" + stamp + "' is not a number");
    if (!out.empty() && !(e.time > out.back().time)) {
      throw std::runtime_error(at + "time stamp " + stamp + " is not after the one on line " +
                               std::to_string(out.back().line));
    }
    e.file = (fs::path(folder) / file).string();
    e.line = line;
    if (!fs::is_regular_file(e.file)) throw std::runtime_error(at + e.file + ": no such file");
    out.push_back(std::move(e));
  }
  if (out.empty())
    throw std::runtime_error(list + ": no frames (every line is empty or a # comment)");
  return out;
}

std::unique_ptr<FrameSource> OpenTumRgbdSource(const std::string& folder,
                                               const SourceOptions& options) {
  return std::make_unique<TumRgbdSource>(folder, options);
}

}  // namespace armsight::sources
